"""Misbehaves: a grasp position with NaN, as Python's json writes it by default."""
import json
import sys


def send(message):
    sys.stdout.write(json.dumps(message) + "\n")
    sys.stdout.flush()


send({"type": "hello", "protocol": 1, "name": "nan", "version": "1"})
identity = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
for line in sys.stdin:
    if json.loads(line)["type"] == "observe":
        send({"type": "propose", "grasps": [{"position": [0.5, float("nan"), 0.2], "rotation": identity,
                                             "grasp_type": "closing", "opening": 0.05}]})
