#!/usr/bin/env python3
"""An independent reader of an MCAP: the mcap library with its ROS 2
decoder (mcap-ros2-support), which parses each channel's ros2msg schema and
decodes every message with it. Prints {topic: [type, messages]} as JSON;
exits 1 naming the message that does not decode."""
import json
import sys

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

counts = {}
with open(sys.argv[1], "rb") as f:
    reader = make_reader(f, decoder_factories=[DecoderFactory()])
    for schema, channel, message, decoded in reader.iter_decoded_messages():
        entry = counts.setdefault(channel.topic, [schema.name, 0])
        entry[1] += 1
        if schema.name == "sensor_msgs/msg/PointCloud2":
            assert len(decoded.data) == decoded.width * decoded.point_step, channel.topic
    summary = reader.get_summary()
    stats = {summary.channels[c].topic: n for c, n in summary.statistics.channel_message_counts.items()}
    assert stats == {t: n for t, (_, n) in counts.items()}, (stats, counts)
print(json.dumps(counts, sort_keys=True))
