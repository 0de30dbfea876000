# An intermittent source (on 1.5 s of every 2 s) heard from a differential-drive base: the
# filter predicts through the silences, and the controller's translations are restricted to the
# base's forward axis.
duration_s: 20
sample_rate: 16000
source:
  random: {range_min: 1.0, range_max: 3.0}
signal:
  type: band_noise
  centre_hz: 1000
  bandwidth_hz: 1000
  intermittency: {period_s: 2.0, duty: 0.75}
snr_db: 15
kinematics: {base: differential, odometry_translation_std: 0.0316}
filter: {odometry_translation_variance: 1.0e-3}   # = odometry_translation_std^2: a worse odometry
likelihood: {frame_s: 0.032, hop_s: 0.016}
