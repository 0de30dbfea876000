#!/usr/bin/env python3
"""The soak's analysis on synthetic data with known answers: the RSS slope, detection and
recovery times, deadline misses inside and outside the faults' windows, audio continuity, the
goals, and that the report renders."""
import random
import unittest

from binloc_system import soak_analysis as sa
from binloc_system import soak_report


class RssTrend(unittest.TestCase):
    def test_slope_of_a_known_leak_through_noise_after_the_warm_up(self):
        rng = random.Random(1)
        # 100 MB, a start-up rise of 20 MB over the first 5 min, then 0.5 MB/h, +-64 kB of noise.
        samples = []
        for i in range(720):  # 1 h every 5 s
            t = 5.0 * i
            kb = 102400 + (20480 * t / 300.0 if t < 300 else 20480 + 512.0 * (t - 300) / 3600.0)
            samples.append((1000.0 + t, kb + rng.uniform(-64, 64)))
        trend = sa.rss_trend(samples, warmup_s=300.0)
        self.assertAlmostEqual(trend['slope_mb_per_h'], 0.5, delta=0.05)
        self.assertEqual(trend['samples'], 660)
        self.assertAlmostEqual(trend['max_mb'], 120.5, delta=0.1)
        # Without the warm-up the start-up rise dominates the fit: why it is left out.
        self.assertGreater(sa.rss_trend(samples, warmup_s=0.0)['slope_mb_per_h'], 5.0)

    def test_a_flat_process_has_zero_slope_and_too_few_samples_give_none(self):
        self.assertEqual(sa.rss_trend([(t, 5000) for t in range(0, 100, 5)], 10.0)['slope_mb_per_h'], 0.0)
        self.assertIsNone(sa.rss_trend([(0.0, 1), (100.0, 2)], 10.0))
        self.assertIsNone(sa.rss_trend([], 10.0))

    def test_linear_fit_is_exact_on_a_line_and_refuses_one_time(self):
        b, a = sa.linear_fit([1.0, 2.0, 4.0], [5.0, 7.0, 11.0])
        self.assertAlmostEqual(b, 2.0)
        self.assertAlmostEqual(a, 3.0)
        with self.assertRaises(ValueError):
            sa.linear_fit([1.0, 1.0], [2.0, 3.0])


class Times(unittest.TestCase):
    series = [(0.0, 'ok'), (1.0, 'ok'), (2.5, 'fault'), (3.0, 'fault'), (4.0, 'ok'), (4.5, 'fault'), (5.0, 'ok')]

    def test_detection_is_the_first_report_after_the_injection(self):
        self.assertEqual(sa.first_time(self.series, 2.0, lambda v: v == 'fault'), 2.5)
        self.assertEqual(sa.first_time(self.series, 3.5, lambda v: v == 'fault'), 4.5)
        self.assertIsNone(sa.first_time(self.series, 2.0, lambda v: v == 'fault', until=2.4))
        self.assertEqual(sa.earliest(None, 3.0, 2.0, None), 2.0)
        self.assertIsNone(sa.earliest(None, None))

    def test_a_counter_detects_at_its_first_rise_after_the_injection(self):
        reports = [(0.0, {'n': 3}), (1.0, {'n': 4}), (2.0, {}), (3.0, {'n': 4}), (4.0, {'n': 6}), (5.0, {'n': 7})]
        n = lambda r: r.get('n')  # noqa: E731
        self.assertEqual(sa.counter_rose(reports, 1.5, n), 4.0)  # 4 before: the rise to 6
        self.assertEqual(sa.counter_rose(reports, 0.5, n), 1.0)
        self.assertEqual(sa.counter_rose(reports, -1.0, n), 1.0)  # no count before: the first is the base
        self.assertIsNone(sa.counter_rose(reports, 5.5, n))

    def test_counter_increments_and_windows(self):
        counts = [(0.0, 0), (1.0, 0), (2.0, 2), (3.0, 2), (10.0, 3), (20.0, 1)]  # 20: a restarted counter
        incs = sa.counter_increments(counts)
        self.assertEqual(incs, [(2.0, 2), (10.0, 1), (20.0, 1)])
        windows = [sa.fault_window(1.5, 2.5), sa.fault_window(19.0, None)]
        self.assertEqual(windows, [(0.5, 4.5), (18.0, 81.0)])
        inside, outside, at = sa.split_by_windows(incs, windows)
        self.assertEqual((inside, outside, at), (3, 1, [(10.0, 1)]))


class AudioClean(unittest.TestCase):
    @staticmethod
    def chunks(n, t0=0.0, index0=0, xruns=0, dt=0.01, frames=441):
        return [(t0 + i * dt, (index0 + i * frames, frames, xruns)) for i in range(n)]

    def test_contiguous_chunks_for_the_hold_are_clean(self):
        c = self.chunks(200)
        self.assertTrue(sa.audio_clean(c, 1.99))
        self.assertFalse(sa.audio_clean(c, 0.5))  # not yet a second of audio
        self.assertFalse(sa.audio_clean(c, 2.5))  # the flow stopped

    def test_an_xrun_or_an_index_jump_within_the_hold_is_not(self):
        before = self.chunks(100)
        after = self.chunks(100, t0=1.0, index0=100 * 441 + 13230, xruns=1)
        c = before + after
        self.assertFalse(sa.audio_clean(c, 1.5))
        self.assertTrue(sa.audio_clean(c, 1.99 + 0.02))  # a full clean second after the jump
        jump = self.chunks(100) + self.chunks(100, t0=1.0, index0=100 * 441 + 1)
        self.assertFalse(sa.audio_clean(jump, 1.5))


class Goals(unittest.TestCase):
    def report(self, **over):
        r = {
            'faults': [{'name': 'bus_off', 'what': 'x', 'lasts_s': 0.3, 'detected_s': 0.2, 'recovered_s': 2.0,
                        'detected_by': 'diag', 'injected_t': 10.0, 'injected': True}],
            'deadline_misses': {'outside_faults': 0, 'inside_faults': 2, 'during_start_up': 0, 'outside_at_s': []},
            'memory': {'/binloc/manager': {'slope_mb_per_h': 0.2, 'samples': 10, 'span_s': 100.0, 'first_mb': 1.0,
                                           'last_mb': 1.0, 'max_mb': 1.0}},
            'crashes': [],
            'bags': {'files': [{'file': 'a.bag', 'bytes': 10, 'messages': 5, 'readable': True}], 'active_left': []},
        }
        r.update(over)
        return r

    def met(self, r):
        return {g: m for g, m, _ in sa.goals(r)}

    def test_all_met(self):
        self.assertTrue(all(self.met(self.report()).values()))

    def test_each_goal_fails_on_its_own_figure(self):
        undetected = [{'name': 'tf_pause', 'lasts_s': 1.0, 'detected_s': None, 'recovered_s': None}]
        m = self.met(self.report(faults=undetected))
        self.assertFalse(m['every fault detected'])
        self.assertFalse(m['every fault recovered'])
        m = self.met(self.report(deadline_misses={'outside_faults': 1}))
        self.assertEqual([g for g, ok in m.items() if not ok], ['zero deadline misses outside the faults'])
        m = self.met(self.report(memory={'/sim/manager': {'slope_mb_per_h': 1.0}}))
        self.assertEqual([g for g, ok in m.items() if not ok], ['memory growth < 1 MB/h'])  # 1.0 is not under 1
        m = self.met(self.report(memory={'/sim/manager': None}))
        self.assertFalse(m['memory growth < 1 MB/h'])  # not measured is not met
        self.assertFalse(self.met(self.report(crashes=['x gone']))['zero crashes'])
        self.assertFalse(self.met(self.report(bags={'files': [], 'active_left': []}))['no bag lost or corrupt'])
        self.assertFalse(self.met(self.report(bags={'files': [{'file': 'a.bag', 'readable': True}],
                                                    'active_left': ['b.bag.active']}))['no bag lost or corrupt'])

    def test_the_report_renders(self):
        r = self.report()
        r.update({'duration_s': 60.0, 'slot_s': 60.0, 'seed': 1, 'started_utc': 'now', 'ended_early': None,
                  'load_average': {'mean': 1.0, 'max': 2.0}, 'memory_warmup_s': 60.0, 'events': [(1.0, 'started')],
                  'localisations': [{'placement': 0, 'completed': True, 'azimuth_error_deg': 1.0, 'range_m': 1.0,
                                     'true_range_m': 1.1, 'range_error_rel': 0.09, 'front_back_correct': True,
                                     'front_back_resolved': True, 'entropy': -6.0}, {'placement': 1, 'completed': False,
                                                                                      'ended': 'e_no_tf'}],
                  'audio': {'chunks': 10, 'xruns': 0, 'inside_faults': 0, 'outside_faults': 0,
                            'missed_by_the_soak': 0, 'capture': {'overruns': '0'}},
                  'can': {'bus-off count': '1'}})
        r['localisation_summary'] = sa.summarise_localisations(r['localisations'])
        self.assertEqual(r['localisation_summary']['completed'], 1)
        r['goals'] = [{'goal': g, 'met': m, 'detail': d} for g, m, d in sa.goals(r)]
        md = soak_report.markdown(r)
        self.assertIn('| 10 | bus_off | 0.3 | yes | 0.20 | diag | yes | 2.00 | 1.70 | none: automatic |', md)
        self.assertIn('| 1 | no (e_no_tf) |', md)
        self.assertIn('ALL GOALS MET', soak_report.summary(r))


if __name__ == '__main__':
    unittest.main()
