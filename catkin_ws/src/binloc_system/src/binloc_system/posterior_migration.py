"""What the /binloc/posterior messages of a bag say about their one source, in either format:
the single-source Posterior of before issue 15 (initialised, hypotheses, mean, ... at the top
level) or the Posterior of tracks with the filter's one track (id 1) that rosbag fix makes of it
(binloc_msgs/migration_rules/Posterior_tracks.bmr). Run it on a bag before and after migrating:
the two outputs must be equal.

  python3 -m binloc_system.posterior_migration BAG [BAG ...]   # {bag's file name: summary}

Each object holds the count of posteriors, the SHA-256 of their serialised source (every byte
after the header in the old format; after the header, the track count and the id in the new
one: the same bytes, because a Track keeps the old fields in their order) and the decoded values
of a few of them (the first, the first initialised one, the middle one and the last)."""
import hashlib
import json
import os
import struct
import sys

import rosbag

TOPIC = '/binloc/posterior'
SINGLE_TRACK_ID = 1


def _header_size(data):
    """Bytes of the serialised std_msgs/Header that starts `data`: seq, stamp, frame_id."""
    (frame_id_length,) = struct.unpack_from('<I', data, 12)
    return 16 + frame_id_length


def source_bytes(data, new_format):
    """The serialised single source of one posterior (see the module's docstring)."""
    start = _header_size(data)
    if not new_format:
        return data[start:]
    count, track_id = struct.unpack_from('<II', data, start)
    if count != 1 or track_id != SINGLE_TRACK_ID:
        raise ValueError('a posterior with %d tracks (first id %d): not a migrated single-source one'
                         % (count, track_id))
    return data[start + 8:]


def source_values(msg):
    """The decoded fields of a posterior's one source, old format or new."""
    src = msg.tracks[0] if hasattr(msg, 'tracks') else msg
    return {'seq': msg.header.seq, 'stamp': [msg.header.stamp.secs, msg.header.stamp.nsecs],
            'frame_id': msg.header.frame_id, 'initialised': src.initialised,
            'hypotheses': [[h.weight] + list(h.mean) + list(h.covariance) for h in src.hypotheses],
            'mean': list(src.mean), 'covariance': list(src.covariance), 'entropy': src.entropy,
            'azimuth': src.azimuth, 'range': src.range, 'most_probable': src.most_probable,
            'front_back_resolved': src.front_back_resolved}


def summary(path, topic=TOPIC):
    digest, messages = hashlib.sha256(), []
    with rosbag.Bag(path) as bag:
        for _, raw, _ in bag.read_messages(topics=[topic], raw=True):
            datatype, data, _, _, pytype = raw
            digest.update(source_bytes(data, 'tracks' in pytype.__slots__))
            messages.append((data, pytype))
    if not messages:
        raise ValueError('%s has no %s messages' % (path, topic))
    decoded = [pytype().deserialize(data) for data, pytype in messages]
    first_initialised = next((i for i, m in enumerate(decoded) if source_values(m)['initialised']), 0)
    picks = sorted({0, first_initialised, len(decoded) // 2, len(decoded) - 1})
    return {'posteriors': len(decoded), 'source_sha256': digest.hexdigest(),
            'samples': {str(i): source_values(decoded[i]) for i in picks}}


def main(argv):
    if not argv:
        sys.stderr.write(__doc__)
        return 2
    json.dump({os.path.basename(path): summary(path) for path in argv}, sys.stdout, indent=1, sort_keys=True)
    sys.stdout.write('\n')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
