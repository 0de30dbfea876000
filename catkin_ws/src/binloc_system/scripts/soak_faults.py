"""The soak's faults: how each is injected through the simulated hardware's hooks (sim.launch's
/sim manager), how long it lasts, and which report of OUR code (not of the simulator) counts as
its detection. Recovery is judged the same way for all (soak.py: Monitor.nominal)."""
import rospy
from std_srvs.srv import Trigger

from binloc_system.soak_analysis import counter_rose as rose, earliest, first_time


def call(service):
    """A std_srvs/Trigger call: (success, message)."""
    try:
        rospy.wait_for_service(service, timeout=5.0)
        res = rospy.ServiceProxy(service, Trigger)()
        return res.success, res.message
    except (rospy.ROSException, rospy.ServiceException) as e:
        return False, str(e)


def bus_command(text):
    rospy.set_param('/sim/can_bus/command', text)
    return call('/sim/can_bus/inject')


def counter(key):
    def get(report):
        try:
            return float(report[2][key])
        except (KeyError, ValueError):
            return None
    return get


def first_log(monitor, t0, words):
    return first_time(monitor.log.copy(), t0, lambda entry: all(w in entry[2] for w in words))


def first_neck_message(monitor, t0, words):
    return first_time(monitor.neck.copy(), t0, lambda d: d[0] >= 2 and any(w in d[1] for w in words))


def first_audio_break(monitor, t0):
    return first_time(monitor.audio_breaks.copy(), t0, lambda _: True)


def first_state(monitor, t0, predicate):
    return first_time(monitor.state.copy(), t0, predicate)


class Fault:
    """name; inject() -> (ok, message); clear() at the end of `lasts_s` (None: nothing to undo);
    detected(monitor, t0) -> the time of our code's first report, or None."""

    def __init__(self, name, what, inject, detected, lasts_s=0.0, clear=None, detected_by=''):
        self.name, self.what, self.inject, self.detected = name, what, inject, detected
        self.lasts_s, self.clear, self.detected_by = lasts_s, clear, detected_by


def all_faults(drop_s):
    return [
        Fault('can_drop_1pct', 'CAN frames dropped at 1%% for %.0f s' % drop_s,
              lambda: bus_command('drop 0.01'),
              lambda m, t0: rose(m.neck.copy(), t0, counter('TPDOs missed')),
              lasts_s=drop_s, clear=lambda: bus_command('drop 0'),
              detected_by='neck diagnostics: TPDOs missed'),
        Fault('heartbeat_stop', "the drive's heartbeat producer stopped",
              lambda: call('/sim/drive/stop_heartbeat'),
              lambda m, t0: earliest(first_neck_message(m, t0, ['heartbeat lost']),
                                     first_log(m, t0, ['CanNeckNodelet', 'heartbeat lost'])),
              detected_by='neck log/diagnostics: heartbeat lost'),
        Fault('over_current', 'an over-current fault of the drive (EMCY 0x2310)',
              lambda: call('/sim/drive/inject_over_current'),
              lambda m, t0: earliest(first_neck_message(m, t0, ['over-current']),
                                     first_log(m, t0, ['CanNeckNodelet', 'over-current'])),
              detected_by='neck log/diagnostics: EMCY over-current'),
        Fault('bus_off', "a bus-off of the master's controller for 300 ms",
              lambda: bus_command('busoff 300 master'),
              lambda m, t0: earliest(rose(m.neck.copy(), t0, counter('bus-off count')),
                                     first_log(m, t0, ['CanNeckNodelet', 'bus-off'])),
              lasts_s=0.3, detected_by='neck log/diagnostics: bus-off'),
        Fault('audio_stall', "the sound card's clock frozen for 0.3 s (an overrun)",
              lambda: call('/sim/fake_audio/stall'),
              lambda m, t0: earliest(first_audio_break(m, t0),
                                     rose(m.capture.copy(), t0, counter('overruns'))),
              lasts_s=0.3, detected_by="capture: the chunks' xrun_count / diagnostics overruns"),
        Fault('audio_unplug', 'the sound card removed for 0.5 s and plugged back',
              lambda: call('/sim/fake_audio/unplug'),
              lambda m, t0: earliest(first_audio_break(m, t0),
                                     rose(m.capture.copy(), t0, counter('reopens')),
                                     first_log(m, t0, ['AudioCapture'])),
              lasts_s=0.5, detected_by="capture: log / the chunks' xrun_count / diagnostics reopens"),
        Fault('tf_pause', 'no tf from the world (odometry) for 1 s',
              lambda: call('/sim/world/pause_tf'),
              lambda m, t0: first_state(m, t0, lambda s: not s['head_pose_known'] or s['exception'] == 'e_no_tf'),
              lasts_s=1.0, detected_by='component state: head pose unknown / e_no_tf'),
    ]
