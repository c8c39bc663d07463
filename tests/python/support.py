"""What the Python tests share: the build tree's paths (from ctest's
environment), scratch folders, the mfal binary, journals."""

import json
import os
import shutil
import subprocess
import tempfile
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
