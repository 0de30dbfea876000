"""The soak's report for people (report.md) and its one-screen summary, from the report dict that
soak.py writes as report.json."""


def _s(x, fmt='%.2f'):
    return 'n/a' if x is None else fmt % x


def summary(r):
    lines = ['soak: %s' % ('ALL GOALS MET' if all(g['met'] for g in r['goals']) else 'GOAL(S) MISSED')]
    lines += ['  [%s] %s: %s' % ('x' if g['met'] else ' ', g['goal'], g['detail']) for g in r['goals']]
    return '\n'.join(lines)


def markdown(r):
    out = ['# Soak with fault injection (make soak)', '',
           'Started %s UTC; %.0f s of schedule, a placement every %.0f s, seed %d; load average during the run '
           'mean %.2f, max %.2f (2 cores, shared).%s' % (
               r['started_utc'], r['duration_s'], r['slot_s'], r['seed'], r['load_average']['mean'],
               r['load_average']['max'], (' **Ended early: %s.**' % r['ended_early']) if r['ended_early'] else ''),
           '', '## Goals', '', '| goal | met | figures |', '|---|---|---|']
    out += ['| %s | %s | %s |' % (g['goal'], 'yes' if g['met'] else '**NO**', g['detail']) for g in r['goals']]

    out += ['', '## Faults', '',
            'Detected: from the injection to the first report by our code (named). Recovered: from the injection to '
            'the first moment the neck is enabled with joint states flowing, the audio has been contiguous for 1 s '
            'and a Localize goal is running with the head pose known, all of it lasting (`--hold`, 2 s) and seen on '
            'reports newer than the detection.',
            '', '| t (s) | fault | lasts (s) | detected | after (s) | by | recovered | after (s) | after its end (s) | '
            'operator actions |', '|---|---|---|---|---|---|---|---|---|---|']
    for f in r['faults']:
        rec = f['recovered_s']
        out.append('| %.0f | %s | %.1f | %s | %s | %s | %s | %s | %s | %s |' % (
            f['injected_t'], f['name'], f['lasts_s'], 'yes' if f['detected_s'] is not None else '**no**',
            _s(f['detected_s']), f['detected_by'], 'yes' if rec is not None else '**no**', _s(rec),
            _s(None if rec is None else rec - f['lasts_s']), ', '.join(f.get('operator', [])) or 'none: automatic'))

    ls = r['localisation_summary']
    out += ['', '## Localisations', '',
            '%d placements, %d completed (an initialised posterior scored against /sim/source_in_head, the goal '
            'uninterrupted since the placement).' % (ls['attempted'], ls['completed'])]
    if ls['completed']:
        out.append('Azimuth error median %.1f deg, max %.1f deg; range error median %.0f %%, max %.0f %%; front/back '
                   'correct %d/%d.' % (ls['azimuth_error_deg_median'], ls['azimuth_error_deg_max'],
                                       100 * ls['range_error_rel_median'], 100 * ls['range_error_rel_max'],
                                       ls['front_back_correct'], ls['completed']))
    out += ['', '| # | completed | azimuth err (deg) | range (m) | true range (m) | range err | front/back | entropy |',
            '|---|---|---|---|---|---|---|---|']
    for l in r['localisations']:
        if 'azimuth_error_deg' in l:
            out.append('| %d | %s | %.1f | %.2f | %.2f | %.0f %% | %s%s | %.2f |' % (
                l['placement'], 'yes' if l['completed'] else 'no (%s)' % l['ended'], l['azimuth_error_deg'],
                l['range_m'], l['true_range_m'], 100 * l['range_error_rel'],
                'correct' if l['front_back_correct'] else 'WRONG',
                '' if l['front_back_resolved'] else ' (ambiguous)', l['entropy']))
        else:
            out.append('| %d | no (%s) | | | | | | |' % (l['placement'], l['ended']))

    unforced = [e for e in r.get('goal_ends', []) if not e['in_fault']]
    out += ['', 'Localize goals ended by an exception: %d inside the faults\' windows, %d outside them%s' % (
        len(r.get('goal_ends', [])) - len(unforced), len(unforced),
        (': ' + '; '.join('at %.0f s %s' % (e['t'], e['why']) for e in unforced)) if unforced else '.')]

    dm, au = r['deadline_misses'], r['audio']
    out += ['', '## Periodic task, audio, CAN', '',
            "- Deadline misses (the component's filter + control tasks, ComponentState.tasks[].deadline_misses): "
            '%d outside the faults\' windows%s, %d inside them, %d during start-up (before the first goal).' % (
                dm['outside_faults'], (' (at %s s)' % ', '.join('%.0f' % t for t, _ in dm['outside_at_s']))
                if dm['outside_at_s'] else '', dm['inside_faults'], dm['during_start_up']),
            "- Audio: %d chunks received; xruns (the chunks' xrun_count) %d, %d inside the faults' windows, %d "
            "outside; capture diagnostics at the end: %s. Index jumps the capture did not count (chunks the soak's "
            "own Python subscriber missed): %d." % (
                au['chunks'], au['xruns'], au['inside_faults'], au['outside_faults'],
                ', '.join('%s %s' % kv for kv in au['capture'].items()), au['missed_by_the_soak']),
            '- CAN neck driver diagnostics at the end: %s.' % ', '.join('%s %s' % kv for kv in r['can'].items())]

    out += ['', '## Resident memory', '',
            'VmRSS of each nodelet manager every few seconds; a least-squares line after a %.0f s warm-up '
            '(rss.csv has the samples).' % r['memory_warmup_s'], '',
            '| manager | slope (MB/h) | samples | over (s) | first (MB) | last (MB) | max (MB) |',
            '|---|---|---|---|---|---|---|']
    for n, t in sorted(r['memory'].items()):
        if t is None:
            out.append('| %s | n/a (too few samples) | | | | | |' % n)
        else:
            out.append('| %s | %+.3f | %d | %.0f | %.1f | %.1f | %.1f |' % (
                n, t['slope_mb_per_h'], t['samples'], t['span_s'], t['first_mb'], t['last_mb'], t['max_mb']))

    b = r['bags']
    out += ['', '## Bags', '',
            '%d segments (rosbag record --split), each opened and read through with the rosbag API; unclosed '
            '(.active): %s.' % (len(b['files']), ', '.join(b['active_left']) or 'none'), '',
            '| bag | MB | messages | readable |', '|---|---|---|---|']
    out += ['| %s | %.1f | %d | %s |' % (f['file'], f['bytes'] / 1e6, f['messages'],
                                         'yes' if f['readable'] else '**no** (%s)' % f.get('error', 'count mismatch'))
            for f in b['files']]
    out += ['', '## Crashes', '', '; '.join(r['crashes']) if r['crashes'] else
            'None: both nodelet managers were the same processes from start to end and still held every nodelet.',
            '', '## Events', '', '```']
    out += ['%7.1f  %s' % (t, text) for t, text in r['events']]
    out += ['```', '']
    return '\n'.join(out)
