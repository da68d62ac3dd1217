"""Misbehaves: starts, and never says hello."""
import time

time.sleep(3600)
