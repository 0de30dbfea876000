"""An estimate of the source in the head frame against the true source in the same frame."""
import math


def wrap(angle):
    """angle in (-pi, pi]."""
    return math.atan2(math.sin(angle), math.cos(angle))


def score(estimate_xy, truth_xy):
    """Azimuth, range and front/back of an estimate (x, y) against the truth (x, y), both in the
    head frame (x forward, y left): a dict of floats and one bool."""
    az_est, az_true = math.atan2(estimate_xy[1], estimate_xy[0]), math.atan2(truth_xy[1], truth_xy[0])
    r_est, r_true = math.hypot(*estimate_xy), math.hypot(*truth_xy)
    return {
        'azimuth_deg': math.degrees(az_est),
        'true_azimuth_deg': math.degrees(az_true),
        'azimuth_error_deg': abs(math.degrees(wrap(az_est - az_true))),
        'range_m': r_est,
        'true_range_m': r_true,
        'range_error_rel': abs(r_est - r_true) / r_true,
        # front/back: on the same side of the interaural axis (the y axis) as the truth
        'front_back_correct': (estimate_xy[0] >= 0.0) == (truth_xy[0] >= 0.0),
    }


def describe(s, entropy=None, resolved=None):
    """One line for people: the estimate against the truth."""
    line = ('azimuth %.1f deg (true %.1f, error %.1f), range %.2f m (true %.2f, error %.0f%%), front/back %s'
            % (s['azimuth_deg'], s['true_azimuth_deg'], s['azimuth_error_deg'], s['range_m'], s['true_range_m'],
               100.0 * s['range_error_rel'], 'correct' if s['front_back_correct'] else 'WRONG'))
    if resolved is not None:
        line += ' (%s)' % ('resolved' if resolved else 'still ambiguous')
    if entropy is not None:
        line += ', entropy %.2f nats' % entropy
    return line


def hypotheses_sides(track):
    """The total weight of a track's hypotheses in front of (x >= 0) and behind the head."""
    front = sum(h.weight for h in track.hypotheses if h.mean[0] >= 0.0)
    back = sum(h.weight for h in track.hypotheses if h.mean[0] < 0.0)
    return front, back
