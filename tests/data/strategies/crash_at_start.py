"""Misbehaves: exits with status 3 before its hello."""
import sys

print("crash_at_start: giving up", file=sys.stderr, flush=True)
sys.exit(3)
