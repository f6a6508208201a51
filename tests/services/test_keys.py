import pytest

from services.db import init_db, make_engine, session_factory, transaction
from services.keys import ApiKeyError, create_key, has_scope, list_keys, revoke_key, verify_key

pytestmark = pytest.mark.unit


@pytest.fixture()
def factory(tmp_path):
    engine = make_engine(f"sqlite:///{tmp_path / 'db' / 'delta.sqlite'}")
    init_db(engine)
    return session_factory(engine)


def test_keys_are_stored_hashed_and_verified(factory):
    with transaction(factory) as db:
        row, key = create_key(db, "kiosk-1", ["upload", "upload"])
    assert key.startswith(f"dk_{row.id}_") and key not in row.key_hash
    with transaction(factory) as db:
        found = verify_key(db, key)
        assert found is not None and found.id == row.id and found.scopes == "upload"
        assert verify_key(db, key[:-1] + ("A" if key[-1] != "A" else "B")) is None
        assert verify_key(db, "not-a-key") is None
        assert has_scope(found, "upload") and not has_scope(found, "read")


def test_admin_holds_every_scope_and_revoked_keys_fail(factory):
    with transaction(factory) as db:
        row, key = create_key(db, "ops", ["admin"])
        assert all(has_scope(row, s) for s in ("upload", "read", "admin"))
    with transaction(factory) as db:
        revoke_key(db, row.id)
    with transaction(factory) as db:
        assert verify_key(db, key) is None
        assert [k.revoked_at is not None for k in list_keys(db)] == [True]


def test_bad_scopes_and_unknown_ids_are_refused(factory):
    with transaction(factory) as db, pytest.raises(ApiKeyError, match="subset of"):
        create_key(db, "x", ["write"])
    with transaction(factory) as db, pytest.raises(ApiKeyError, match="no API key"):
        revoke_key(db, "missing")
