import sqlite3

import pytest

from services.db import init_db, make_engine, session_factory
from services.models import ApiKey, ScanSession, Tenant

pytestmark = pytest.mark.unit


def test_a_database_from_before_tenants_is_upgraded_in_place(tmp_path):
    path = tmp_path / "delta.sqlite"
    with sqlite3.connect(path) as conn:  # the tables as they were before tenants
        conn.execute("CREATE TABLE api_keys (id VARCHAR(16) PRIMARY KEY, name VARCHAR(200), "
                     "scopes VARCHAR(100), key_hash VARCHAR(64), created_at DATETIME, "
                     "revoked_at DATETIME)")
        conn.execute("CREATE TABLE scan_sessions (id VARCHAR(16) PRIMARY KEY, state VARCHAR(16), "
                     "subject_sex VARCHAR(8), label VARCHAR(200), recording_key VARCHAR(300), "
                     "recording_bytes BIGINT, created_by VARCHAR(16), created_at DATETIME, "
                     "updated_at DATETIME)")
        conn.execute("INSERT INTO api_keys VALUES ('k1', 'old', 'read', 'h', "
                     "'2026-01-01 00:00:00', NULL)")
        conn.execute("INSERT INTO scan_sessions VALUES ('s1', 'open', NULL, NULL, NULL, NULL, "
                     "'k1', '2026-01-01 00:00:00', '2026-01-01 00:00:00')")
    engine = make_engine(f"sqlite:///{path}")
    init_db(engine)
    init_db(engine)  # idempotent
    with session_factory(engine)() as db:
        assert db.get(Tenant, "default") is not None
        assert db.get(ApiKey, "k1").tenant_id == "default"
        session = db.get(ScanSession, "s1")
        assert session.tenant_id == "default" and session.recording_deleted_at is None
