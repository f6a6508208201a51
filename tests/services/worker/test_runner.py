import pytest

from services.worker import runner

pytestmark = pytest.mark.unit


def _raising(exc: ImportError):
    def import_module(name):
        raise exc

    return import_module


def test_only_the_pipeline_module_itself_missing_counts_as_missing(monkeypatch):
    monkeypatch.setattr(runner, "import_module", _raising(ModuleNotFoundError(
        f"No module named {runner.PIPELINE!r}", name=runner.PIPELINE)))
    with pytest.raises(runner.PipelineMissing):
        runner.load_pipeline()
    for bug in (ModuleNotFoundError("No module named 'jax'", name="jax"),
                ImportError("cannot import name 'fit' from 'delta_core.stages'",
                            name="delta_core.stages")):
        monkeypatch.setattr(runner, "import_module", _raising(bug))
        with pytest.raises(ImportError) as raised:
            runner.load_pipeline()
        assert raised.value is bug


def test_drop_round_removes_that_rounds_state_and_parts_only(tmp_path):
    import io

    from services.storage import LocalStore

    store = LocalStore(tmp_path)
    prefix = "tenants/t/jobs/j/work"
    names = ["stage2/state_0.npz", "stage2/part_0_0.npz", "stage2/part_0_1.npz",
             "stage2/state_1.npz", "stage2/part_1_0.npz", "stage1.npz"]
    for name in names:
        store.put_file(f"{prefix}/{name}", io.BytesIO(b"x"))
    ctx = runner.WorkerContext(settings=None, db=None, store=store)
    runner.drop_round(ctx, prefix, 0, 2)
    left = sorted(k[len(prefix) + 1:] for k in store.list(prefix))
    assert left == ["stage1.npz", "stage2/part_1_0.npz", "stage2/state_1.npz"]
