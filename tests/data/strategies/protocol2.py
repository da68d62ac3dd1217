"""Misbehaves: speaks a protocol version that oacbench does not."""
import json
import sys

sys.stdout.write(json.dumps({"type": "hello", "protocol": 2, "name": "future", "version": "9"}) + "\n")
sys.stdout.flush()
for line in sys.stdin:
    pass
