"""Start-up hook, imported by the installed ``hylear_sumo_gym.pth``: registers the env with Gymnasium.

It adds one finder to ``sys.meta_path`` that waits, doing nothing else, for the first import of
``gymnasium.envs``; when that module has run it calls
:func:`hylear_sumo.gym_registration.register_envs` and removes itself. Programs that never import
gymnasium pay only for importing this file. Any failure is swallowed: a start-up file must never stop
Python from starting.
"""

from __future__ import annotations

import sys

_TARGET = "gymnasium.envs"


def _register() -> None:
    try:
        from hylear_sumo.gym_registration import register_envs

        register_envs()
    except Exception:  # noqa: BLE001 - never break the user's import of gymnasium
        pass


class _GymnasiumEnvsHook:
    def find_spec(self, fullname, path=None, target=None):
        if fullname != _TARGET:
            return None
        try:
            sys.meta_path.remove(self)
        except ValueError:
            pass
        spec = None
        for finder in sys.meta_path:
            find = getattr(finder, "find_spec", None)
            if find is not None:
                spec = find(fullname, path, target)
                if spec is not None:
                    break
        if spec is None or spec.loader is None or not hasattr(spec.loader, "exec_module"):
            return spec
        run = spec.loader.exec_module

        def exec_module(module):
            run(module)
            _register()

        spec.loader.exec_module = exec_module
        return spec


def install() -> None:
    if _TARGET in sys.modules:  # gymnasium already imported (a late install): register now
        _register()
    elif not any(isinstance(f, _GymnasiumEnvsHook) for f in sys.meta_path):
        sys.meta_path.insert(0, _GymnasiumEnvsHook())


install()
