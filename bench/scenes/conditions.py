"""The named conditions of the broad Monte Carlo (issue #18), each a set of scene parameters.

Parameters (scene.render reads them; defaults in DEFAULTS):
  head          kemar | sphere | kemar_scaled_<s>: the head the scene is rendered with (heads.py)
  replay_hrtf   kemar | own: the SOFA file binloc_replay is given (kemar: its default, no --hrtf)
  signal        band (white noise, 4th-order Butterworth 500-1500 Hz) | speech (espeak-ng)
  snr_db        target power at the ears (mean of both ears, over the time the target is on,
                reverberation included) over the white sensor noise power per ear, broadband
  elevation_deg the source's elevation seen from the ears (anechoic scenes); None: ear height
  rt60_s        a 3-D shoebox room with this RT60 (room.py); None: anechoic
  babble_snr_db diffuse babble (BABBLE_TALKERS espeak-ng talkers on a sphere), target over babble
  interferer_db an independent band noise at another azimuth, its power relative to the target
  talk_until_s  the target falls silent at this time (the sensor noise continues)
  motion        rotate_translate (still 1 s, turn +-45 deg until 4 s, slide 1 m along the turned
                interaural axis away from the source until 10 s, still) | static
  duration_s    length of the scene
Seeds fix the geometry and the signals; a seed gives the same source azimuth, range and head
turn in every anechoic condition (rooms draw their own geometry), so conditions compare per seed.
"""

DEFAULTS = {"head": "kemar", "replay_hrtf": "kemar", "signal": "band", "snr_db": 20.0, "elevation_deg": None,
            "rt60_s": None, "babble_snr_db": None, "interferer_db": None, "talk_until_s": None,
            "motion": "rotate_translate", "duration_s": 14.0}

CONDITIONS = {
    "paper": {},
    "elev_up13": {"elevation_deg": 13.0},
    "elev_up20": {"elevation_deg": 20.0},
    "elev_up30": {"elevation_deg": 30.0},
    "elev_up40": {"elevation_deg": 40.0},
    "elev_down20": {"elevation_deg": -20.0},
    "room_rt03_band": {"rt60_s": 0.3},
    "room_rt06_band": {"rt60_s": 0.6},
    "room_rt09_band": {"rt60_s": 0.9},
    "room_rt03_speech": {"rt60_s": 0.3, "signal": "speech"},
    "room_rt06_speech": {"rt60_s": 0.6, "signal": "speech"},
    "room_rt09_speech": {"rt60_s": 0.9, "signal": "speech"},
    "babble_15db": {"babble_snr_db": 15.0, "snr_db": 40.0},
    "babble_10db": {"babble_snr_db": 10.0, "snr_db": 40.0},
    "interferer_6db": {"interferer_db": -6.0},
    "speech_20db": {"signal": "speech"},
    "speech_m5db": {"signal": "speech", "snr_db": -5.0},
    "sphere_kemar_model": {"head": "sphere"},
    "sphere_own_sofa": {"head": "sphere", "replay_hrtf": "own"},
    "kemar_x1.1_kemar_model": {"head": "kemar_scaled_1.10"},
    "kemar_x1.1_own_sofa": {"head": "kemar_scaled_1.10", "replay_hrtf": "own"},
    "talker_3s_then_silent": {"signal": "speech", "talk_until_s": 3.0},
    "static_head": {"motion": "static"},
}


def condition(name):
    if name not in CONDITIONS:
        raise KeyError(f"unknown condition '{name}'; known: {', '.join(CONDITIONS)}")
    p = dict(DEFAULTS)
    p.update(CONDITIONS[name])
    return p
