"""Waits of the rostests: on conditions, with wall-clock timeouts, never on fixed sleeps."""
import time


def wait_for_newer(messages, timeout=10.0):
    """Until a message arrives after the call (messages: a list a subscriber appends to); True if one did."""
    seen = len(messages)
    deadline = time.time() + timeout
    while len(messages) <= seen and time.time() < deadline:
        time.sleep(0.05)
    return len(messages) > seen


def wait_for(condition, timeout=20.0):
    """Until condition() is true or `timeout` wall seconds pass; condition()'s last value."""
    deadline = time.time() + timeout
    while not condition() and time.time() < deadline:
        time.sleep(0.05)
    return condition()
