"""Reads every message of a bag `dcabot export --rosbag` wrote, with ROS's own
Python reader (Debian's python3-rosbag; the classes come from the bag's message
definitions), and checks what a run of DURATION_S seconds must give.
Usage: rosbag_read.py BAG DURATION_S SENSORS(0|1)"""
import collections
import sys

import rosbag

bag_file, duration_s, sensors = sys.argv[1], float(sys.argv[2]), sys.argv[3] == "1"
cycles = round(duration_s / 0.1)  # control period 0.1 s
expected = {"/odom": cycles, "/ground_truth": cycles, "/tf": cycles, "/dca/signals": cycles,
            "/tf_static": 1, "/dca/antigen_map": 1}
if sensors:
    # laser and camera at 10 Hz; sonar: two arrays firing one transducer each every 0.04 s
    expected.update({"/scan": cycles, "/camera/image/compressed": cycles,
                     "/sonar": 2 * round(duration_s / 0.04)})
counts = collections.Counter()
last = {}
problems = []
with rosbag.Bag(bag_file) as bag:
    for topic, msg, t in bag.read_messages():
        counts[topic] += 1
        if topic in last and t < last[topic]:
            problems.append(f"{topic}: time goes back at {t.to_sec()}")
        last[topic] = t
        if hasattr(msg, "header") and msg.header.stamp != t:
            problems.append(f"{topic}: header stamp {msg.header.stamp.to_sec()} != bag time")
        if topic == "/scan" and (len(msg.ranges) != 181 or max(msg.ranges) > msg.range_max):
            problems.append(f"/scan: {len(msg.ranges)} ranges, max {max(msg.ranges)}")
        if topic == "/camera/image/compressed" and bytes(msg.data[:2]) != b"\xff\xd8":
            problems.append("/camera/image/compressed: not a JPEG")
        if topic == "/dca/signals" and (len(msg.data) != 3 or msg.layout.dim[0].label
                                        != "pamp,danger,safe"):
            problems.append("/dca/signals: not [pamp, danger, safe]")
        if topic == "/dca/antigen_map" and len(msg.markers[0].points) == 0:
            problems.append("/dca/antigen_map: no wedges")
for topic, n in sorted(expected.items()):
    if counts[topic] != n:
        problems.append(f"{topic}: {counts[topic]} messages, expected {n}")
for topic in sorted(set(counts) - set(expected)):
    problems.append(f"{topic}: not expected ({counts[topic]} messages)")
odom_end = last["/odom"].to_sec() if "/odom" in last else None
if odom_end is None or abs(odom_end - duration_s) > 1e-9:
    problems.append(f"/odom ends at {odom_end}, not {duration_s}")
for topic, n in sorted(counts.items()):
    print(f"{topic}: {n}")
if problems:
    print("\n".join(problems), file=sys.stderr)
    sys.exit(1)
