"""binloc_replay --bag: on static.bag its EST.csv equals, row for row as printed, that of the WAV
route (--wav --trajectory) on the bag's audio and tf extracted here independently with rosbag and
tf2's Python API; on info_gradient.bag (the head moves) it agrees with that route to 1e-5 (tf2's
Python lookups take the time through a float, 0.24 us steps at today's epoch, where the tool's
are exact to the ns) and its final estimate is at the true source; a bad bag (not a bag, no audio
topic, no head frame, samples lost, a rate change, tf of the head missing for longer than
--max-tf-gap) gives one line naming the problem and exit status 1."""
import csv
import math
import os
import shutil
import subprocess
import tempfile
import unittest
import warnings

import numpy as np
import rosbag
import rospy
import tf2_ros

HERE = os.path.dirname(os.path.abspath(__file__))
FIXTURES = os.path.join(HERE, '..', '..', '..', '..', 'rosbag_fixtures')
HEADER = 't,x_head,y_head,cov_xx,cov_xy,cov_yy,entropy,hypotheses,x_world,y_world'
REPLAY = shutil.which('binloc_replay')


def replay(*args):
    return subprocess.run([REPLAY] + list(args), capture_output=True, text=True, timeout=120)


def extract(bag_path, wav, traj, world='odom', head='head'):
    """The bag's audio from the first message at whose stamp tf knows the head (float32 WAV) and
    the head pose sampled from tf every 10 ms from that stamp (TRAJ.csv, lossless), the rule
    bag_recording.h states."""
    from scipy.io import wavfile
    warnings.filterwarnings('ignore', message='(translation|rotation) should be of type')
    tf = tf2_ros.Buffer(cache_time=rospy.Duration(24 * 3600), debug=False)
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, _ in bag.read_messages(topics=['/tf', '/tf_static']):
            for tr in msg.transforms:
                (tf.set_transform_static if topic == '/tf_static' else tf.set_transform)(tr, 'bag')
        chunks, start, rate = [], None, None
        for _, msg, _ in bag.read_messages(topics=['/binloc/audio']):
            rate = msg.sample_rate
            if start is None and tf.can_transform(world, head, msg.header.stamp):
                start = msg.header.stamp
            if start is not None:
                chunks.append(np.asarray(msg.samples, dtype=np.float32).reshape(-1, 2))
    audio = np.concatenate(chunks)
    duration = len(audio) / rate
    with open(traj, 'w') as f:
        f.write('t,x,y,yaw\n')
        k = 0
        while k * 0.01 < duration + 0.01:
            stamp = start + rospy.Duration(0, k * 10 ** 7)
            if not tf.can_transform(world, head, stamp):
                break
            tr = tf.lookup_transform(world, head, stamp).transform
            q = tr.rotation
            yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
            f.write('%r,%r,%r,%r\n' % (k * 0.01, tr.translation.x, tr.translation.y, yaw))
            last_t = k * 0.01
            k += 1
    audio = audio[:min(len(audio), int(math.floor(last_t * rate)))]
    wavfile.write(wav, int(round(rate)), audio)


def write_audio_bag(path, chunks, tf_hole=None):
    """A bag with /binloc/audio: chunks of (sample_rate, first_sample_index, frames), 10 ms apart
    from t = 1000 s; with tf_hole (from, to) in s after the start, also odom -> head on /tf at
    100 Hz from 0.1 s before the audio to 0.1 s after it, none in the hole."""
    from binloc_msgs.msg import BinauralAudio
    from geometry_msgs.msg import TransformStamped
    from tf2_msgs.msg import TFMessage
    with rosbag.Bag(path, 'w') as bag:
        if tf_hole is not None:
            for k in range(-10, len(chunks) + 11):
                if tf_hole[0] <= k * 0.01 < tf_hole[1]:
                    continue
                tr = TransformStamped()
                tr.header.stamp, tr.header.frame_id, tr.child_frame_id = rospy.Time(1000 + k * 0.01), 'odom', 'head'
                tr.transform.translation.x, tr.transform.rotation.w = 0.001 * k, 1.0
                bag.write('/tf', TFMessage(transforms=[tr]), tr.header.stamp)
        for i, (rate, first, frames) in enumerate(chunks):
            msg = BinauralAudio(sample_rate=rate, channel_count=2, channel_names=['left', 'right'],
                                first_sample_index=first, samples=[0.0] * (2 * frames))
            msg.header.stamp = rospy.Time(1000 + i * 0.01)
            bag.write('/binloc/audio', msg, msg.header.stamp)


class ReplayBag(unittest.TestCase):
    def setUp(self):
        self.assertIsNotNone(REPLAY, 'binloc_replay is not on PATH: source the workspace (scripts/env.sh)')
        self.out = tempfile.mkdtemp(prefix='binloc_replay_bag_')

    def tearDown(self):
        shutil.rmtree(self.out)

    def path(self, name):
        return os.path.join(self.out, name)

    def test_bag_route_equals_wav_route(self):
        bag = os.path.join(FIXTURES, 'static.bag')
        p = replay('--bag', bag, '--out', self.path('bag.csv'))
        self.assertEqual(p.returncode, 0, p.stderr)
        extract(bag, self.path('in.wav'), self.path('traj.csv'))
        p = replay('--wav', self.path('in.wav'), '--trajectory', self.path('traj.csv'), '--out', self.path('wav.csv'))
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(self.path('bag.csv')) as f:
            from_bag = f.read().splitlines()
        with open(self.path('wav.csv')) as f:
            from_wav = f.read().splitlines()
        self.assertEqual(from_bag[0], HEADER)
        self.assertGreater(len(from_bag), 150)  # 20 Hz over the bag's ~9 s with a head pose
        self.assertTrue(any(row.split(',')[1] for row in from_bag[1:]), 'no initialised row')
        self.assertEqual(from_bag, from_wav)

    def test_export_replays_to_the_same_estimates(self):
        # --export-wav / --export-trajectory write the two inputs the bag route read: replayed
        # with --wav and --trajectory they give the bag route's EST.csv, row for row; the audio is
        # the one extracted independently above, sample for sample.
        from scipy.io import wavfile
        for name in ('info_gradient.bag', 'static.bag'):
            bag = os.path.join(FIXTURES, name)
            wav, traj = self.path(name + '.wav'), self.path(name + '.csv')
            p = replay('--bag', bag, '--export-wav', wav, '--export-trajectory', traj)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(p.stderr, '', 'an export alone replays nothing')
            p = replay('--bag', bag, '--out', self.path('bag.csv'))
            self.assertEqual(p.returncode, 0, p.stderr)
            p = replay('--wav', wav, '--trajectory', traj, '--out', self.path('wav.csv'))
            self.assertEqual(p.returncode, 0, p.stderr)
            with open(self.path('bag.csv')) as f:
                from_bag = f.read().splitlines()
            with open(self.path('wav.csv')) as f:
                from_wav = f.read().splitlines()
            self.assertGreater(len(from_bag), 150, name)
            self.assertEqual(from_bag, from_wav, name)
            extract(bag, self.path('x.wav'), self.path('x.csv'))
            rate, exported = wavfile.read(wav)
            expected_rate, expected = wavfile.read(self.path('x.wav'))
            self.assertEqual(rate, expected_rate)
            self.assertEqual(exported.dtype, np.float32)
            np.testing.assert_array_equal(exported, expected)
            with open(traj) as f:
                self.assertEqual(f.readline().strip(), 't,x,y,yaw')
                exported_poses = np.loadtxt(f, delimiter=',')
            expected_poses = np.loadtxt(self.path('x.csv'), delimiter=',', skiprows=1)
            self.assertEqual(exported_poses.shape, expected_poses.shape)
            np.testing.assert_allclose(exported_poses[:, :3], expected_poses[:, :3], atol=1e-5)
            yaw_error = np.angle(np.exp(1j * (exported_poses[:, 3] - expected_poses[:, 3])))  # unwrapped there
            np.testing.assert_allclose(yaw_error, 0.0, atol=1e-5)

    def test_moving_head_agrees_and_ends_at_the_true_source(self):
        bag = os.path.join(FIXTURES, 'info_gradient.bag')
        p = replay('--bag', bag, '--out', self.path('EST.csv'))
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(self.path('EST.csv')) as f:
            rows = list(csv.DictReader(f))
        self.assertGreater(len(rows), 200)  # 20 Hz over more than 10 s
        extract(bag, self.path('in.wav'), self.path('traj.csv'))
        p = replay('--wav', self.path('in.wav'), '--trajectory', self.path('traj.csv'), '--out', self.path('wav.csv'))
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(self.path('wav.csv')) as f:
            from_wav = list(csv.DictReader(f))
        self.assertEqual(len(rows), len(from_wav))
        for a, b in zip(rows, from_wav):
            for key in a:
                self.assertEqual(a[key] == '', b[key] == '', (key, a, b))
                if a[key]:
                    x, y = float(a[key]), float(b[key])
                    self.assertLessEqual(abs(x - y), 1e-5 * max(1.0, abs(x)), (key, a['t'], x, y))
        from binloc_system.bag import Run
        run = Run(bag)
        truth = run.source_in('odom', run.end - 0.2)  # the trajectory's world frame is odom; 0.2 s: inside the tf
        last = rows[-1]
        error = math.hypot(float(last['x_world']) - truth[0], float(last['y_world']) - truth[1])
        print('binloc_replay --bag info_gradient.bag: final estimate (%s, %s), truth (%.3f, %.3f), error %.3f m' % (
            last['x_world'], last['y_world'], truth[0], truth[1], error))
        self.assertLess(error, 0.1)

    def assertRefused(self, args, *needles, status=1):
        p = replay(*(args + ['--out', self.path('E.csv')]))
        self.assertEqual(p.returncode, status, p.stderr)
        self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
        for needle in needles:
            self.assertIn(needle, p.stderr)

    def test_not_a_bag(self):
        with open(self.path('junk.bag'), 'w') as f:
            f.write('not a bag')
        self.assertRefused(['--bag', self.path('junk.bag')], 'junk.bag', 'not a readable bag')
        self.assertRefused(['--bag', self.path('absent.bag')], 'absent.bag', 'not a readable bag')

    def test_missing_topic_or_frame(self):
        bag = os.path.join(FIXTURES, 'static.bag')
        self.assertRefused(['--bag', bag, '--audio-topic', '/mic'], 'no message on /mic')
        self.assertRefused(['--bag', bag, '--head-frame', 'ear'], 'no tf odom -> ear')
        self.assertRefused(['--bag', bag, '--wav', 'x.wav'], '--wav excludes --bag', status=2)  # bad usage

    def test_lost_samples(self):
        write_audio_bag(self.path('gap.bag'), [(44100.0, 0, 441), (44100.0, 441, 441), (44100.0, 1000, 441)])
        self.assertRefused(['--bag', self.path('gap.bag')], 'message 3', 'first_sample_index 1000, expected 882',
                           'samples lost')

    def test_tf_gap(self):
        chunks = [(44100.0, 441 * i, 441) for i in range(200)]  # 2 s
        write_audio_bag(self.path('tf_gap.bag'), chunks, tf_hole=(0.5, 1.0))
        self.assertRefused(['--bag', self.path('tf_gap.bag')], 'no transform odom -> head for 0.51 s after t = 0.49 s',
                           '--max-tf-gap 0.25 s')
        write_audio_bag(self.path('tf_ok.bag'), chunks, tf_hole=(0.5, 0.7))  # 0.21 s: within the default
        p = replay('--bag', self.path('tf_ok.bag'), '--out', self.path('ok.csv'))
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertRefused(['--bag', self.path('tf_ok.bag'), '--max-tf-gap', '0.1'], 'for 0.21 s after t = 0.49 s')

    def test_rate_change(self):
        write_audio_bag(self.path('rate.bag'), [(44100.0, 0, 441), (48000.0, 441, 480)])
        self.assertRefused(['--bag', self.path('rate.bag')], 'message 2', 'from 44100 to 48000 Hz')


if __name__ == '__main__':
    unittest.main()
