"""Proposes one grasp whose label lists the file descriptors this process has open."""
import json
import os
import sys


def send(message):
    sys.stdout.write(json.dumps(message) + "\n")
    sys.stdout.flush()


send({"type": "hello", "protocol": 1, "name": "open_fds", "version": "1"})
for line in sys.stdin:
    if json.loads(line)["type"] == "observe":
        fds = sorted(int(fd) for fd in os.listdir("/proc/self/fd"))
        send({"type": "propose", "grasps": [{"position": [0.5, 0, 0.2], "rotation": [[1, 0, 0], [0, -1, 0], [0, 0, -1]],
                                             "grasp_type": "closing", "opening": 0.05, "label": json.dumps(fds)}]})
