# A short, fixed scenario for the end-to-end test: a source 2 m away at 60 deg (front left),
# 6 s. Front/back is ambiguous at rest; any motion that turns the head resolves it.
duration_s: 6
sample_rate: 16000
source: {position: [1.0, 1.732]}
signal: {type: band_noise, centre_hz: 1000, bandwidth_hz: 1000}
snr_db: 20
likelihood: {frame_s: 0.032, hop_s: 0.016}
