# Stage 2 output for one filter step: one Track per source. header.frame_id is the head frame,
# header.stamp the analysis window's time. Until several sources are tracked, the filter makes
# exactly one track (id 1), uninitialised until it self-initialises.
std_msgs/Header header
Track[] tracks
