"""Python round trips of the binloc messages (the genpy side of the generated code)."""
import io
import unittest

from binloc_msgs.msg import BinauralAudio, Hypothesis, Posterior, Track


def round_trip(msg):
    buf = io.BytesIO()
    msg.serialize(buf)
    out = type(msg)()
    out.deserialize(buf.getvalue())
    return out


class RoundTrip(unittest.TestCase):
    def test_binaural_audio(self):
        a = BinauralAudio(sample_rate=48000.0, channel_count=2, channel_names=['left', 'right'],
                          first_sample_index=2 ** 40 + 3, xrun_count=1, samples=[0.25, -0.25, 1.0, -1.0])
        b = round_trip(a)
        self.assertEqual(b.first_sample_index, 2 ** 40 + 3)
        self.assertEqual(list(b.samples), [0.25, -0.25, 1.0, -1.0])
        self.assertEqual(b.channel_names, ['left', 'right'])

    def test_posterior(self):
        first = Track(id=1, initialised=True, entropy=1.5, azimuth=0.3, range=2.0, most_probable=1,
                      hypotheses=[Hypothesis(weight=0.4, mean=[1.0, 2.0], covariance=[1, 0, 0, 1]),
                                  Hypothesis(weight=0.6, mean=[-1.0, 2.0], covariance=[2, 0.1, 0.1, 1])])
        second = Track(id=2 ** 32 - 1, initialised=False)
        q = round_trip(Posterior(tracks=[first, second]))
        self.assertEqual([t.id for t in q.tracks], [1, 2 ** 32 - 1])
        self.assertEqual(len(q.tracks[0].hypotheses), 2)
        self.assertAlmostEqual(q.tracks[0].hypotheses[1].covariance[1], 0.1)
        self.assertEqual(q.tracks[0].most_probable, 1)
        self.assertTrue(q.tracks[0].initialised)
        self.assertFalse(q.tracks[1].initialised)
        self.assertEqual(len(q.tracks[1].hypotheses), 0)


if __name__ == '__main__':
    unittest.main()
