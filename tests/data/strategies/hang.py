"""Misbehaves: says hello, then never answers an observe."""
import json
import sys
import time

sys.stdout.write(json.dumps({"type": "hello", "protocol": 1, "name": "hang", "version": "1"}) + "\n")
sys.stdout.flush()
for line in sys.stdin:
    if json.loads(line)["type"] == "observe":
        time.sleep(3600)
