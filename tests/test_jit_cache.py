"""numba's cache is kept in step with every kernel source (hylear_sumo/jit_cache.py): an edit of one
kernel module invalidates the cached kernels of every module, the callers of its kernels among them."""

from hylear_sumo import jit_cache


def fake_package(root):
    for rel in jit_cache.KERNEL_MODULES:
        src = root / rel
        src.parent.mkdir(parents=True, exist_ok=True)
        src.write_text(f"# {rel}\n")
        cache = src.parent / "__pycache__"
        cache.mkdir(exist_ok=True)
        for suffix in ("nbi", "nbc"):
            (cache / f"{src.stem}.kernel-12.py311.{suffix}").write_bytes(b"x")
        (cache / f"{src.stem}.cpython-311.pyc").write_bytes(b"x")
    return root


def cached(root):
    return sorted(p.name for p in root.rglob("*.nb[ic]"))


def test_a_kernel_edit_invalidates_every_kernel_cache_and_nothing_else(tmp_path, monkeypatch):
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    pkg = fake_package(tmp_path / "pkg")
    assert len(cached(pkg)) == 2 * len(jit_cache.KERNEL_MODULES)
    assert jit_cache.ensure_fresh(pkg)  # no stamp yet: caches of unknown sources go
    assert cached(pkg) == [] and len(list(pkg.rglob("*.pyc"))) == len(jit_cache.KERNEL_MODULES)

    search_cache = pkg / "pomdp" / "__pycache__" / "search_kernel.advance-40.py311.nbi"
    search_cache.write_bytes(b"x")
    jit_cache._checked.discard(pkg)
    assert not jit_cache.ensure_fresh(pkg) and search_cache.exists()  # same sources: the cache stays
    assert not jit_cache.ensure_fresh(pkg)  # once per process

    (pkg / "geometry_kernel.py").write_text("# edited\n")  # a callee of search_kernel's callees' kind
    jit_cache._checked.discard(pkg)
    assert jit_cache.ensure_fresh(pkg) and not search_cache.exists()


def test_the_cache_under_numba_cache_dir_is_the_one_kept(tmp_path, monkeypatch):
    pkg = fake_package(tmp_path / "pkg")
    user = tmp_path / "numba-cache"
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(user))
    mirror = user / str(pkg / "pomdp").lstrip("/")
    mirror.mkdir(parents=True)
    (mirror / "kernels.model_step-90.py311.nbc").write_bytes(b"x")
    assert jit_cache.ensure_fresh(pkg)
    assert not list(mirror.glob("*.nbc")) and (mirror / jit_cache.STAMP_NAME).exists()
    assert len(cached(pkg)) == 2 * len(jit_cache.KERNEL_MODULES)  # the in-tree folders are not numba's here
