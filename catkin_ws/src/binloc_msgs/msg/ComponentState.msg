# The component-state port of binloc (in the manner of genom_state): task accounts, the active
# activities with their codel, the last exception raised, and the health of the in ports.
std_msgs/Header header
TaskState[] tasks
ActivityState[] activities     # the active ones (empty when idle)
string last_exception          # GenoM name, e.g. e_audio_gap; empty if none was raised
string last_exception_detail
string strategy
uint64 windows                 # stage-1 windows analysed
uint64 filter_steps
uint64 audio_gaps              # lost-samples events detected in the audio stream
uint64 activity_pauses         # Localize pauses on short outages (outage_grace) since the start
uint64 audio_dropped_chunks    # chunks refused because every slot was in flight
uint64 late_chunk_waits        # filter runs that waited (at most late_chunk_grace) for an overdue chunk
float64 audio_age              # s since the newest audio chunk arrived; -1 before the first
# Bad numbers: each is detected, counted and skipped; a non-finite posterior is never published
uint64 nonfinite_chunks        # audio chunks holding NaN or Inf samples
uint64 nonfinite_samples       # the NaN or Inf samples in them
uint64 nonfinite_windows       # stage-1 windows not analysed: they held non-finite samples
uint64 silent_windows          # stage-1 windows not analysed: digital silence, or no energy in its band
uint64 nonfinite_inputs        # head poses (tf) or neck positions that were not finite: ignored
uint64 posterior_rejections    # non-finite posteriors: not published, filter reset (e_nonfinite_posterior)
uint64 filter_invalid_likelihood_points  # log-likelihood grid points that were NaN or +inf
uint64 filter_rejected_components  # likelihood components with a non-finite mean or weight, or no width
uint64 filter_rejected_motions     # head motions that were not finite: prediction skipped
uint64 filter_failed_innovations   # hypothesis updates without a finite innovation: left out
uint64 filter_failed_downdates     # hypothesis updates whose covariance downdate failed: prior kept
uint64 filter_dropped_hypotheses   # hypotheses that became non-finite or singular: removed
uint64 filter_skipped_updates      # updates that changed nothing (no usable component or pair)
uint64 filter_resets               # the faults emptied the mixture: the filter started over
uint64 filter_outlier_windows      # active windows no hypothesis explains: not assimilated
uint64 filter_reinitialisations    # restarts on consistent outlier windows (a source elsewhere)
bool head_pose_known           # odom -> head was known at the last window's time
bool neck_fault
bool sched_fifo                # the task thread runs under SCHED_FIFO
bool memory_locked             # mlockall succeeded
