# The seed paper's simulated condition (Bustamante et al., ICASSP 2016, section 4.1): the KEMAR
# head, white noise through a 1 kHz-wide band-pass centred on 1 kHz, SNR 20 dB, one static
# source at a random azimuth all round and 1 to 3 m away, 20 s, filter at 20 Hz, control at 10 Hz.
# Run: binloc_sim --scenario paper.yaml --strategy info_gradient --seed 1 --out run.csv
duration_s: 20
sample_rate: 16000          # Hz; the HRIRs are resampled to it (the band is 0.5-1.5 kHz)
hrtf: {path: /usr/share/libmysofa/MIT_KEMAR_normal_pinna.sofa, grid_step_deg: 1}
source:
  random: {range_min: 1.0, range_max: 3.0, azimuth_min_deg: -180, azimuth_max_deg: 180}
signal: {type: band_noise, centre_hz: 1000, bandwidth_hz: 1000}
snr_db: 20
initial_pose: {x: 0, y: 0, yaw_deg: 0, neck_deg: 0}
kinematics:
  base: holonomic           # the paper's 3-D command (two translations, one rotation)
  neck_time_constant_s: 0.05
  actuation_noise: 0.02
  odometry_translation_std: 0.0158   # m per sqrt(m): filter.odometry_translation_variance = 2.5e-4
  odometry_rotation_std: 0.0158      # rad per sqrt(rad)
limits:
  max_linear_speed: 0.3
  max_linear_accel: 0.5
  max_yaw_rate: 1.0
  max_yaw_accel: 2.0
  max_base_yaw_rate: 0.8
joints:                     # the head's joints, base side first: one yaw neck
  - {name: neck_joint, axis: yaw, min: -2.0, max: 2.0, max_speed: 1.0}
likelihood:
  window_s: 0.05            # one likelihood per 50 ms: the 20 Hz filter
  frame_s: 0.032            # 512 samples at 16 kHz
  hop_s: 0.016
  band_low_hz: 500
  band_high_hz: 1500
controller:
  period: 0.1
  keep_out_radius: 0.5
  rotation_rate: 0.5
  circular_speed: 0.2
