# One running activity instance of the binloc component and the codel it is in.
string name               # e.g. Localize
uint32 instance           # sequence number of the request
string codel              # start, exec or stop
string paused_on          # the outage (e_no_audio, e_audio_gap, e_no_tf, e_neck_fault) the instance is paused on; empty: running
string pause_detail
float64 paused_for        # s the pause has lasted; beyond the outage_grace parameter the instance ends with paused_on
