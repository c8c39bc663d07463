"""cmake --install puts the package into site-packages under the prefix,
where it finds the installed plugins and schemas (not the build tree's)."""

import json
import math
import os
import subprocess
import sys

from support import SOURCE_DIR, ScratchTest

SCRIPT = """
import json, os, mfal
campaign = mfal.load_campaign(os.path.join(%r, "campaigns", "test", "forrester.json"))
result = mfal.System(campaign).evaluate([0.75], level=1)
print(json.dumps({"module": mfal.__file__, "manifests": sorted({p["manifest"] for p in mfal.plugins()}),
                  "robustness": result["robustness"]}))
""" % SOURCE_DIR


class InstallTest(ScratchTest):
    def test_the_installed_package_uses_the_installed_plugins(self):
        prefix = self.path("prefix")
        subprocess.run([os.environ["CMAKE_COMMAND"], "--install", os.environ["MFAL_BUILD_DIR"], "--prefix", prefix],
                       check=True, capture_output=True)
        site = os.path.join(prefix, os.environ["MFAL_PYTHON_INSTALL_DIR"])
        env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "MFAL_PLUGIN_PATH")}
        env["PYTHONPATH"] = site
        p = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True, env=env, cwd=self.dir)
        self.assertEqual(p.returncode, 0, p.stderr)
        out = json.loads(p.stdout)
        self.assertTrue(out["module"].startswith(site), out["module"])
        plugins = os.path.join(prefix, os.environ["MFAL_INSTALL_PLUGIN_DIR"])
        self.assertTrue(out["manifests"])
        self.assertTrue(all(m.startswith(plugins) for m in out["manifests"]), out["manifests"][:3])
        self.assertAlmostEqual(out["robustness"], (6 * 0.75 - 2) ** 2 * math.sin(12 * 0.75 - 4), delta=1e-12)
        self.assertTrue(os.access(os.path.join(prefix, "bin", "mfal-convert-policy"), os.X_OK))
