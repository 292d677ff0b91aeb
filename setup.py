"""Build hook: ships ``hylear_sumo_gym.pth``, the start-up file that registers ``hylear_sumo/CTS-v0``.

Gymnasium 1.x no longer loads the ``gymnasium.envs`` entry points (pyproject.toml still declares
ours), so the wheel and the editable install carry a ``.pth`` file that imports
:mod:`hylear_sumo._gym_hook`, which registers the env once gymnasium is imported. Everything else
about the package is in pyproject.toml.
"""

from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.command.editable_wheel import editable_wheel

PTH_NAME = "hylear_sumo_gym.pth"
#: A .pth line that starts with "import" is executed at start-up; a failure must not stop Python.
PTH_TEXT = 'import sys; exec("try:\\n import hylear_sumo._gym_hook\\nexcept Exception:\\n pass")\n'


class BuildPyWithPth(build_py):
    def run(self):
        super().run()
        target = Path(self.build_lib, PTH_NAME)
        target.write_text(PTH_TEXT)

    def get_outputs(self, include_bytecode=True):
        return [*super().get_outputs(include_bytecode), str(Path(self.build_lib, PTH_NAME))]


class EditableWheelWithPth(editable_wheel):
    def _install_namespaces(self, installation_dir, pth_prefix):
        super()._install_namespaces(installation_dir, pth_prefix)
        Path(installation_dir, PTH_NAME).write_text(PTH_TEXT)


setup(cmdclass={"build_py": BuildPyWithPth, "editable_wheel": EditableWheelWithPth})
