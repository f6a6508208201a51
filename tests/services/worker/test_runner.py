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
