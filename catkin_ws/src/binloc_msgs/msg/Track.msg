# One tracked source: the posterior over its position s = (x, y) in the frame of the Posterior
# that holds it (its header.frame_id, the head frame). s is the source's projection onto the
# horizontal plane of the ears: a talker above or below the ears (stage 1 allows -20 to +40 deg
# by default, likelihood.elevation_min_deg/max_deg) is tracked at its horizontal position, and
# its height is not estimated.
uint32 id                    # names the track for its whole life; 0 names none (binloc's single track is 1)
bool initialised             # false until the filter has self-initialised from active windows
Hypothesis[] hypotheses      # the Gaussian mixture, heaviest first
float64[2] mean              # m, moment-matched mean (x, y)
float64[4] covariance        # m^2, moment-matched covariance, row-major 2x2
float64 entropy              # nats, 1 + ln(2 pi) + 0.5 ln det(covariance)
float64 azimuth              # rad, atan2(y, x) of the moment-matched mean
float64 range                # m, |mean|: the horizontal range (not the distance to a raised source)
uint32 most_probable         # index into hypotheses
bool front_back_resolved     # true when the weight on the other side of the interaural axis is negligible
