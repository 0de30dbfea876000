"""The soak's analysis (make soak), free of ROS so that it can be tested on synthetic data: the
resident-memory trend, when a fault was detected and when the system was back to nominal, which
deadline misses fall outside the faults' windows, and whether the goals are met."""


def linear_fit(ts, ys):
    """Least-squares line y = a + b t: (b, a). Needs two distinct t."""
    n = len(ts)
    if n < 2:
        raise ValueError('a line needs at least two samples, got %d' % n)
    mt, my = sum(ts) / n, sum(ys) / n
    stt = sum((t - mt) ** 2 for t in ts)
    if stt == 0.0:
        raise ValueError('a line needs samples at two different times')
    b = sum((t - mt) * (y - my) for t, y in zip(ts, ys)) / stt
    return b, my - b * mt


def rss_trend(samples, warmup_s):
    """samples: [(t s, VmRSS kB)] of one process. The line fitted after `warmup_s` from the first
    sample, as MB per hour (1 MB = 1024 kB, as /proc counts), with the first and last RSS. None when
    fewer than 3 samples are past the warm-up."""
    if not samples:
        return None
    t0 = samples[0][0]
    kept = [(t, kb) for t, kb in samples if t - t0 >= warmup_s]
    if len(kept) < 3:
        return None
    slope_kb_per_s, _ = linear_fit([t for t, _ in kept], [kb for _, kb in kept])
    return {
        'slope_mb_per_h': slope_kb_per_s * 3600.0 / 1024.0,
        'samples': len(kept),
        'span_s': kept[-1][0] - kept[0][0],
        'first_mb': kept[0][1] / 1024.0,
        'last_mb': kept[-1][1] / 1024.0,
        'max_mb': max(kb for _, kb in samples) / 1024.0,
    }


def first_time(series, t0, predicate, until=None):
    """series: [(t, value)] in time order. The first t >= t0 (and <= until) whose value satisfies
    `predicate`, or None."""
    for t, v in series:
        if t < t0:
            continue
        if until is not None and t > until:
            return None
        if predicate(v):
            return t
    return None


def counter_rose(series, t0, key_of):
    """Detection by a counter: the first report at or after t0 whose count (key_of(report) ->
    number, or None when the report lacks it) exceeds the last count before t0 (or the first
    one after t0, when there was none before), or None."""
    base = None
    for t, v in series:
        value = key_of(v)
        if value is None:
            continue
        if t >= t0 and base is not None and value > base:
            return t
        if t < t0 or base is None:
            base = value
    return None


def earliest(*times):
    """The earliest of the times that are not None, or None."""
    known = [t for t in times if t is not None]
    return min(known) if known else None


def counter_increments(series):
    """series: [(t, cumulative count)]: [(t, increase)] for every sample where the count rose (a
    count that fell, a restarted counter, counts from zero again)."""
    out, last = [], None
    for t, c in series:
        if last is not None:
            rise = c - last if c >= last else c
            if rise > 0:
                out.append((t, rise))
        last = c
    return out


def inside(t, windows):
    return any(a <= t <= b for a, b in windows)


def split_by_windows(increments, windows):
    """(count inside the windows, count outside, [(t, n) outside])."""
    ins = sum(n for t, n in increments if inside(t, windows))
    outs = [(t, n) for t, n in increments if not inside(t, windows)]
    return ins, sum(n for _, n in outs), outs


def fault_window(injected, recovered, margin_before=1.0, margin_after=2.0, unrecovered_s=60.0):
    """The time a fault may legitimately disturb the periodic task: from a little before the
    injection to a little after the recovery (or unrecovered_s after the injection)."""
    end = recovered if recovered is not None else injected + unrecovered_s
    return injected - margin_before, end + margin_after


def audio_clean(recent, t, hold_s=1.0, max_gap_s=0.1):
    """Audio chunks contiguous (no index jump, no xrun) and arriving without a gap over the hold_s
    up to t (recent: [(arrival t, (first_sample_index, frames, xrun_count))])."""
    recent = [a for a in recent if t - hold_s <= a[0] <= t]
    if len(recent) < 2 or t - recent[-1][0] > max_gap_s or recent[0][0] > t - hold_s + max_gap_s:
        return False
    for (ta, a), (tb, b) in zip(recent, recent[1:]):
        if tb - ta > max_gap_s or b[2] != a[2] or b[0] != a[0] + a[1]:
            return False
    return True


def summarise_localisations(locs):
    """locs: dicts with azimuth_error_deg, range_error_rel, front_back_correct (score.score) and
    completed. Counts and error statistics of the completed ones."""
    done = [l for l in locs if l.get('completed')]
    out = {'attempted': len(locs), 'completed': len(done)}
    if done:
        az = sorted(l['azimuth_error_deg'] for l in done)
        rg = sorted(l['range_error_rel'] for l in done)
        out.update({
            'azimuth_error_deg_median': az[len(az) // 2], 'azimuth_error_deg_max': az[-1],
            'range_error_rel_median': rg[len(rg) // 2], 'range_error_rel_max': rg[-1],
            'front_back_correct': sum(1 for l in done if l['front_back_correct']),
        })
    return out


def goals(report, max_growth_mb_per_h=1.0):
    """[(goal, met, detail)] from the report's figures."""
    faults = report['faults']
    undetected = [f['name'] for f in faults if f['detected_s'] is None]
    unrecovered = [f['name'] for f in faults if f['recovered_s'] is None]
    misses_out = report['deadline_misses']['outside_faults']
    growth = {name: t['slope_mb_per_h'] if t else None for name, t in report['memory'].items()}
    too_much = {n: g for n, g in growth.items() if g is None or g >= max_growth_mb_per_h}
    crashes = report['crashes']
    bags = report['bags']
    bad_bags = [b['file'] for b in bags['files'] if not b['readable']] + bags['active_left']
    return [
        ('every fault detected', bool(faults) and not undetected,
         '%d/%d%s' % (len(faults) - len(undetected), len(faults),
                      (': not ' + ', '.join(undetected)) if undetected else '')),
        ('every fault recovered', bool(faults) and not unrecovered,
         '%d/%d%s' % (len(faults) - len(unrecovered), len(faults),
                      (': not ' + ', '.join(unrecovered)) if unrecovered else '')),
        ('zero deadline misses outside the faults', misses_out == 0, '%d outside' % misses_out),
        ('memory growth < %.0f MB/h' % max_growth_mb_per_h, not too_much,
         ', '.join('%s %s' % (n, 'n/a' if g is None else '%+.2f MB/h' % g) for n, g in sorted(growth.items()))),
        ('zero crashes', not crashes, 'none' if not crashes else '; '.join(crashes)),
        ('no bag lost or corrupt', bool(bags['files']) and not bad_bags,
         '%d bags, %d bad%s' % (len(bags['files']), len(bad_bags),
                                (': ' + ', '.join(bad_bags)) if bad_bags else '')),
    ]
