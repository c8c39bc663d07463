"""What the Python tests share: the build tree's paths (from ctest's
environment), scratch folders, the mfal binary, journals."""

import json
import os
import shutil
import signal
import subprocess
import tempfile
import threading
import time
import unittest

SOURCE_DIR = os.environ["MFAL_SOURCE_DIR"]
BINARY = os.environ["MFAL_BINARY"]
PLUGIN_DIR = os.environ["MFAL_PLUGIN_DIR"]
CONVERTER = os.path.join(SOURCE_DIR, "tools", "convert_policy.py")


class ScratchTest(unittest.TestCase):
    """A test with its own empty folder, removed afterwards."""

    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="mfal-py-")
        self.addCleanup(shutil.rmtree, self.dir, True)

    def path(self, *parts):
        return os.path.join(self.dir, *parts)

    def write_json(self, name, doc):
        with open(self.path(name), "w") as f:
            json.dump(doc, f)
        return self.path(name)


def mfal(*args, check=True, env=None):
    """Runs the mfal binary; returns the completed process (text output)."""
    p = subprocess.run([BINARY, *args], capture_output=True, text=True, env=env)
    if check and p.returncode != 0:
        raise AssertionError("mfal %s failed (%d): %s" % (" ".join(args), p.returncode, p.stderr))
    return p


def read_journal(path):
    """(header, evaluations) of a journal.jsonl."""
    with open(path) as f:
        lines = [json.loads(line) for line in f if line.strip()]
    return lines[0], lines[1:]


def env_with_plugins(*folders):
    """os.environ with MFAL_PLUGIN_PATH set to `folders`."""
    env = dict(os.environ)
    env["MFAL_PLUGIN_PATH"] = ":".join(folders)
    return env


def interrupted(call, after):
    """Calls call() with a SIGINT to this process `after` seconds in, as Ctrl-C
    sends it, under Python's own handler (installed here: a process started
    with SIGINT ignored has none). Returns (the KeyboardInterrupt, seconds
    from the signal to it, seconds the call ran); fails if call() returns."""
    sent = []

    def send():
        time.sleep(after)
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    sender = threading.Thread(target=send)
    start = time.monotonic()
    try:
        sender.start()
        try:
            call()
        except KeyboardInterrupt as e:
            end = time.monotonic()
            return e, end - sent[0], end - start
        raise AssertionError("the call returned before the SIGINT")
    finally:
        sender.join()
        signal.signal(signal.SIGINT, previous)
