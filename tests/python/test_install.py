"""`cmake --install` puts a package that works from where it landed, plots included."""
import os
import subprocess
import sys

from conftest import example


def test_the_installed_package_imports_and_plans(tmp_path):
    build, cmake = os.environ["COGRASP_BUILD_DIR"], os.environ.get("CMAKE_COMMAND", "cmake")
    subprocess.run([cmake, "--install", build, "--prefix", tmp_path / "prefix"], check=True, capture_output=True)
    site = tmp_path / "prefix" / "lib" / "python3" / "dist-packages"
    code = f"""
import cograsp
assert cograsp.__file__.startswith({str(site)!r}), cograsp.__file__
plan = cograsp.plan(cograsp.load_scenario({example("joint_line.yaml")!r}), grid=(22, 110, 5))
plan.write({str(tmp_path / "plan")!r})
"""
    env = {**os.environ, "PYTHONPATH": str(site)}
    subprocess.run([sys.executable, "-c", code], check=True, cwd=tmp_path, env=env)
    assert os.path.getsize(tmp_path / "plan" / "plan.png") > 10000  # the plot script came along
