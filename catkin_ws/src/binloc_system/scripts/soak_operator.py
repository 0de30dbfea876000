"""The soak's operator: what a person (or the robot's mission layer) does around binloc, and
nothing more. It takes only the documented actions:
- the neck driver says "call recover" (a drive fault, a lost heartbeat): ~recover; it says
  "(call ~enable)": ~enable. A bus-off is left to the driver, which resumes by itself;
- a Localize goal that ended (an exception after a fault) is sent again once the neck is
  operational, the audio flows and the component knows the head pose;
- a new placement of the source: ~reset the filter, then a new Localize goal.
Every action is logged as an event."""
import threading

import actionlib
import rospy
from actionlib_msgs.msg import GoalStatus
from binloc_msgs.msg import LocalizeAction, LocalizeGoal
from binloc_msgs.srv import Reset

from soak_faults import call

TERMINAL = (GoalStatus.SUCCEEDED, GoalStatus.ABORTED, GoalStatus.REJECTED, GoalStatus.PREEMPTED,
            GoalStatus.RECALLED, GoalStatus.LOST)


class Operator:
    def __init__(self, monitor, events, strategy='info_gradient', neck='/binloc/neck'):
        self.monitor, self.events, self.neck = monitor, events, neck
        self.goal = LocalizeGoal(strategy=strategy, entropy_threshold=-100.0, timeout=0.0)
        self.client = actionlib.SimpleActionClient('/binloc/localize', LocalizeAction)
        self.wanted = False
        self.goal_sent_at = None
        self.busy = threading.Lock()  # one neck service call at a time, off the schedule's thread
        self.last_neck_call = -1e9
        self.results = []  # (t, exception, detail) of goals that ended

    def wait_ready(self, within=120.0):
        if not self.client.wait_for_server(rospy.Duration(within)):
            raise RuntimeError('no Localize action server at /binloc/localize within %.0f s' % within)

    def new_goal(self, reset_filter):
        if reset_filter:
            try:
                rospy.wait_for_service('/binloc/reset', 5.0)
                rospy.ServiceProxy('/binloc/reset', Reset)()
            except (rospy.ROSException, rospy.ServiceException) as e:
                self.events.log('operator: /binloc/reset failed: %s' % e)
        self.client.send_goal(self.goal, done_cb=self.on_done)
        self.goal_sent_at = rospy.get_time()
        self.wanted = True

    def on_done(self, status, result):
        if status == GoalStatus.PREEMPTED:
            return  # our own new goal replaced it
        why = (result.exception + (': ' + result.detail if result.detail else '')) if result else 'no result'
        self.results.append((rospy.get_time(), why))
        self.events.log('component: Localize ended (%s)' % why)

    def step(self):
        """Called a few times a second by the schedule."""
        now = rospy.get_time()
        d = self.monitor.neck.last()
        if d is not None and now - self.last_neck_call > 3.0 and not self.busy.locked():
            level, message = d[1][0], d[1][1]
            if level == 2 and 'call recover' in message:
                self.neck_action('recover', message)
            elif level == 1 and 'call ~enable' in message:
                self.neck_action('enable', message)
        state = self.monitor.state_last
        if (self.wanted and self.client.get_state() in TERMINAL and now - self.goal_sent_at > 1.0
                and self.monitor.neck_nominal(now) and self.monitor.audio_clean(now)
                and state is not None and state[1]['head_pose_known']):
            self.events.log('operator: neck operational, audio flowing, head pose known: Localize goal sent again')
            self.new_goal(reset_filter=False)

    def neck_action(self, action, why):
        self.last_neck_call = rospy.get_time()
        self.events.log('operator: neck says "%s": calling ~%s' % (why, action))

        def run():
            with self.busy:
                ok, message = call('%s/%s' % (self.neck, action))
                self.events.log('operator: ~%s: %s (%s)' % (action, 'done' if ok else 'FAILED', message))
        threading.Thread(target=run, daemon=True).start()

    def stop(self):
        self.wanted = False
        self.client.cancel_all_goals()
