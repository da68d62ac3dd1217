"""Writes its lines with print() and never flushes: Python's stdout to a pipe
is block-buffered, so this works only because the harness starts it with
PYTHONUNBUFFERED=1."""
import json
import sys

print(json.dumps({"type": "hello", "protocol": 1, "name": "unflushed", "version": "1"}))
for line in sys.stdin:
    if json.loads(line)["type"] == "observe":
        print('{"type": "propose", "grasps": []}')
