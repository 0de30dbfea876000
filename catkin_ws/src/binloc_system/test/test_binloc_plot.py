"""binloc_plot.py on a fixture bag, on an EST.csv with its trajectory, and on bad inputs."""
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, '..', 'scripts', 'binloc_plot.py')
FIXTURE = os.path.join(HERE, '..', '..', '..', '..', 'rosbag_fixtures', 'info_gradient.bag')


def run(*args):
    return subprocess.run([sys.executable, TOOL] + list(args), capture_output=True, text=True, timeout=120)


class PlotTool(unittest.TestCase):
    def setUp(self):
        self.out = tempfile.mkdtemp(prefix='binloc_plot_')

    def assertPngs(self, name):
        for kind in ('trajectory', 'entropy'):
            path = os.path.join(self.out, '%s_%s.png' % (name, kind))
            with open(path, 'rb') as f:
                self.assertEqual(f.read(8), b'\x89PNG\r\n\x1a\n', path)
            self.assertGreater(os.path.getsize(path), 10000, path)

    def test_bag_prints_the_final_estimate_against_the_truth(self):
        p = run('--bag', FIXTURE, '--out', self.out)
        self.assertEqual(p.returncode, 0, p.stderr)
        # the fixture's own live run ends resolved, behind-left, at the keep-out radius
        self.assertIn('final estimate (track 1): azimuth', p.stdout)
        self.assertIn('front/back correct (resolved)', p.stdout)
        self.assertPngs('info_gradient')

    def test_csv_with_trajectory(self):
        est, traj = os.path.join(self.out, 'EST.csv'), os.path.join(self.out, 'TRAJ.csv')
        with open(traj, 'w') as f:
            f.write('t,x,y,yaw\n0,0,0,0\n2,0,0,1.0\n')
        with open(est, 'w') as f:
            f.write('t,x_head,y_head,cov_xx,cov_xy,cov_yy,entropy,hypotheses,x_world,y_world\n')
            f.write('0,,,,,,,0,,\n')
            for k in range(1, 40):
                t = 0.05 * k
                f.write('%g,1.0,0.5,%g,0,%g,-2.0,2,1.0,0.5\n' % (t, 0.1 / k, 0.05 / k))
        p = run('--csv', est, '--trajectory', traj, '--source', '1', '0.5', '--out', self.out)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertPngs('EST')

    def test_bad_inputs_give_one_line_reasons(self):
        p = run('--bag', os.path.join(self.out, 'missing.bag'), '--out', self.out)
        self.assertEqual(p.returncode, 1)
        self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
        self.assertIn('no such file', p.stderr)
        junk = os.path.join(self.out, 'junk.bag')
        with open(junk, 'w') as f:
            f.write('not a bag')
        p = run('--bag', junk, '--out', self.out)
        self.assertEqual(p.returncode, 1)
        self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
        bad = os.path.join(self.out, 'bad.csv')
        with open(bad, 'w') as f:
            f.write('a,b\n1,2\n')
        p = run('--csv', bad, '--out', self.out)
        self.assertEqual(p.returncode, 1)
        self.assertIn('expected a header with t,x_head', p.stderr)


if __name__ == '__main__':
    unittest.main()
