"""Build hooks: the package data that lives outside the package, and the start-up file of the env.

- ``networks/`` and ``routes/`` (the SUMO networks, routes and the town's config) stay at the top of
  the source checkout, where the README's commands name them; the build copies them into the wheel as
  ``hylear_sumo/data/networks`` and ``hylear_sumo/data/routes``, which :func:`hylear_sumo.config.data_root`
  finds in an installed package (a source checkout and an editable install read them in place).
- ``hylear_sumo_gym.pth``, the start-up file that registers ``hylear_sumo/CTS-v0``: Gymnasium 1.x no
  longer loads the ``gymnasium.envs`` entry points (pyproject.toml still declares ours), so the wheel
  and the editable install carry a ``.pth`` file that imports :mod:`hylear_sumo._gym_hook`, which
  registers the env once gymnasium is imported.

Everything else about the package is in pyproject.toml; MANIFEST.in puts the data folders in the sdist.
"""

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.command.editable_wheel import editable_wheel

ROOT = Path(__file__).resolve().parent
#: Folders of the checkout that the wheel carries under hylear_sumo/data/.
DATA_DIRS = ("networks", "routes")
PTH_NAME = "hylear_sumo_gym.pth"
#: A .pth line that starts with "import" is executed at start-up; a failure must not stop Python.
PTH_TEXT = 'import sys; exec("try:\\n import hylear_sumo._gym_hook\\nexcept Exception:\\n pass")\n'


def _data_files() -> list[Path]:
    """The data files, relative to the checkout (sorted: the wheel's content does not depend on the disk)."""
    return sorted(p.relative_to(ROOT) for name in DATA_DIRS for p in (ROOT / name).rglob("*") if p.is_file())


class BuildPyWithPth(build_py):
    def run(self):
        super().run()
        Path(self.build_lib, PTH_NAME).write_text(PTH_TEXT)
        if getattr(self, "editable_mode", False):
            return  # an editable install reads the checkout's folders in place
        for rel in _data_files():
            target = Path(self.build_lib, "hylear_sumo", "data", rel)
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(ROOT / rel, target)

    def get_outputs(self, include_bytecode=True):
        data = [str(Path(self.build_lib, "hylear_sumo", "data", rel)) for rel in _data_files()]
        return [*super().get_outputs(include_bytecode), str(Path(self.build_lib, PTH_NAME)), *data]


class EditableWheelWithPth(editable_wheel):
    def _install_namespaces(self, installation_dir, pth_prefix):
        super()._install_namespaces(installation_dir, pth_prefix)
        Path(installation_dir, PTH_NAME).write_text(PTH_TEXT)


setup(cmdclass={"build_py": BuildPyWithPth, "editable_wheel": EditableWheelWithPth})
