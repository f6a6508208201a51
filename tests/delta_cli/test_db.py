import os
import shutil
import subprocess
import sys

import pytest
from alembic.autogenerate import compare_metadata
from alembic.runtime.migration import MigrationContext

from services.db import head_revision, make_engine
from services.models import Base

pytestmark = pytest.mark.integration


def _delta(env, *args):
    return subprocess.run([sys.executable, "-m", "delta_cli", *args], env=env,
                          capture_output=True, text=True, timeout=60)


def test_db_upgrade_makes_the_schema_of_a_fresh_sqlite_file(tmp_path):
    env = {**os.environ, "DELTA_DATA_DIR": str(tmp_path), "DELTA_ENV": "development"}
    env.pop("DELTA_DATABASE_URL", None)
    head = head_revision()
    before = _delta(env, "db", "current")
    assert before.returncode == 1 and before.stdout == f"none (the head is {head})\n"
    done = _delta(env, "db", "upgrade")
    assert done.returncode == 0, done.stderr
    assert done.stdout == f"delta: database schema upgraded from none to {head}\n"
    again = _delta(env, "db", "upgrade")
    assert again.stdout == f"delta: database schema at {head}, nothing to do\n"
    now = _delta(env, "db", "current")
    assert now.returncode == 0 and now.stdout == f"{head} (head)\n"
    engine = make_engine(f"sqlite:///{tmp_path / 'delta.sqlite'}")  # the default database
    with engine.connect() as conn:
        assert compare_metadata(MigrationContext.configure(conn), Base.metadata) == []
    engine.dispose()


def test_db_upgrade_errors_are_one_line(tmp_path):
    env = {**os.environ, "DELTA_DATA_DIR": str(tmp_path), "DELTA_ENV": "development"}
    env.pop("DELTA_DATABASE_URL", None)
    out = _delta(env, "db", "upgrade", "--revision", "nosuch")
    assert out.returncode == 1 and out.stderr.count("\n") == 1
    assert out.stderr.startswith("delta: error: cannot upgrade the database: ")
    assert "nosuch" in out.stderr


def test_db_revision_autogenerates_nothing_while_the_models_match_the_revisions(
        tmp_path, monkeypatch):
    import services.db
    from delta_cli import main

    migrations = tmp_path / "migrations"  # a copy: the new revision is written there
    shutil.copytree(services.db.MIGRATIONS, migrations,
                    ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(services.db, "MIGRATIONS", migrations)
    monkeypatch.setenv("DELTA_DATA_DIR", str(tmp_path))
    monkeypatch.delenv("DELTA_DATABASE_URL", raising=False)
    services.db._scripts.cache_clear()
    head = len(list((migrations / "versions").glob("[0-9]*_*.py")))
    try:
        assert main(["db", "upgrade"]) == 0
        assert main(["db", "revision", "-m", "nothing new", "--autogenerate"]) == 0
    finally:
        services.db._scripts.cache_clear()
    (made,) = (migrations / "versions").glob(f"{head + 1:04d}_*.py")
    text = made.read_text()
    assert made.name == f"{head + 1:04d}_nothing_new.py"
    assert f"down_revision: str | None = '{head:04d}'" in text
    assert "op." not in text, text  # no schema change the revisions lack
