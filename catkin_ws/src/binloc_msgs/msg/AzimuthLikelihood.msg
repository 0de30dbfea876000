# Stage 1 output for one analysis window: the concentrated log-likelihood over azimuth,
# marginalised over the source's elevation within the likelihood's elevation range (the HRTF
# rings from likelihood.elevation_min_deg to elevation_max_deg; 0 to 0: the horizontal model).
# header.stamp is the time of the window's centre; azimuths are in header.frame_id ("head"),
# REP-103: 0 ahead, +pi/2 left, in (-pi, pi].
std_msgs/Header header
float64[] azimuth            # rad, the grid
float64[] log_likelihood     # one per grid point, normalised so that its maximum is 0
float64 best_azimuth         # rad, argmax with sub-grid refinement
float64[] peak_azimuth       # rad, the main local maxima, strongest first (the front/back pair)
float64[] peak_log_likelihood
bool active                  # source-present decision of the activity detector
float64 statistic            # detector statistic (energy of the best direction / noise variance)
float64 threshold            # detector threshold for the configured false-alarm rate
float64 noise_variance       # running estimate of the per-ear, per-bin noise variance
