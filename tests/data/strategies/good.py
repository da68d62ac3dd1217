#!/usr/bin/env python3
"""A well-behaved external strategy for the tests (protocol version 1,
docs/strategies.md): it proposes the same two grasps every time, and the
second one's label echoes what it was told (trial, cycle, batch, the seed of
begin_trial, the left image's size, which files exist, how many earlier
attempts and outcomes, the cloud's point count, the oracle's objects), so the
test can check the observe message from the strategy's side."""
import json
import os
import sys


def send(message):
    sys.stdout.write(json.dumps(message, allow_nan=False) + "\n")
    sys.stdout.flush()


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", path
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def ply_vertices(path):
    with open(path, "rb") as f:
        for raw in f:
            line = raw.decode("ascii").strip()
            if line.startswith("element vertex"):
                return int(line.split()[2])
            if line == "end_header":
                return -1
    return -1


send({"type": "hello", "protocol": 1, "name": "good", "version": "1.2"})
print("good: started", file=sys.stderr, flush=True)
seed, outcomes = None, 0
for line in sys.stdin:
    message = json.loads(line)
    if message["type"] == "begin_trial":
        seed, outcomes = message["seed"], 0
    elif message["type"] == "outcome":
        outcomes += 1
    elif message["type"] == "observe":
        files = message["files"]
        width, height = png_size(files["left"])
        echo = {"trial": message["trial"], "cycle": message["cycle"], "batch": message["batch"], "seed": seed,
                "width": width, "height": height,
                "files": sorted(k for k, path in files.items() if os.path.isfile(path)),
                "earlier": len(message["earlier"]), "outcomes": outcomes,
                "cloud_points": ply_vertices(files["cloud"]) if "cloud" in files else -1,
                "oracle_objects": [o["name"] for o in message.get("oracle", {}).get("objects", [])]}
        send({"type": "propose", "grasps": [
            {"position": [0.5, -0.2, 0.3], "rotation": [[0, 1, 0], [1, 0, 0], [0, 0, -1]],
             "grasp_type": "closing", "opening": 0.05},
            {"position": [0.45, 0.125, 0.0625],
             "rotation": [[0.8660254037844387, -0.5, 0], [0.5, 0.8660254037844387, 0], [0, 0, 1]],
             "grasp_type": "opening", "opening": 0.01, "approach_distance": 0.12,
             "target_point": [0.45, 0.125, 0.02], "target_radius": 0.03, "target_object": 1,
             "score": 0.75, "label": json.dumps(echo), "pinch": True, "approach_until_touch": True}],
            "perceived_points": [[0.4, 0.1, 0.0], [0.5, 0.1, 0.01]]})
