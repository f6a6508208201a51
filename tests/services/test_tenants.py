import pytest

from services.db import init_db, make_engine, session_factory, transaction
from services.keys import ApiKeyError, create_key, has_scope, list_keys, verify_key
from services.tenants import (
    TenantError,
    create_tenant,
    disable_tenant,
    job_work_prefix,
    list_tenants,
    session_prefix,
    update_tenant,
)

pytestmark = pytest.mark.unit


@pytest.fixture()
def factory(tmp_path):
    engine = make_engine(f"sqlite:///{tmp_path / 'delta.sqlite'}")
    init_db(engine)
    return session_factory(engine)


def test_keys_belong_to_a_tenant_the_default_one_when_none_is_named(factory):
    with transaction(factory) as db:
        create_tenant(db, "clinic-2", "Clinic 2", avatar_retention_days=90)
        plain, _ = create_key(db, "kiosk", ["upload"])
        clinic, _ = create_key(db, "kiosk", ["upload"], "clinic-2")
    assert (plain.tenant_id, clinic.tenant_id) == ("default", "clinic-2")
    with transaction(factory) as db:
        assert [t.id for t in list_tenants(db)] == ["clinic-2", "default"]
        assert [k.id for k in list_keys(db, "clinic-2")] == [clinic.id]
        with pytest.raises(TenantError, match="no tenant 'nope'"):
            create_key(db, "x", ["read"], "nope")


def test_disabling_a_tenant_stops_its_keys(factory):
    with transaction(factory) as db:
        create_tenant(db, "gym")
        _, gym_key = create_key(db, "k", ["read"], "gym")
        _, other = create_key(db, "k", ["read"])
    with transaction(factory) as db:
        assert verify_key(db, gym_key) is not None
        disable_tenant(db, "gym")
    with transaction(factory) as db:
        assert verify_key(db, gym_key) is None and verify_key(db, other) is not None
        with pytest.raises(ApiKeyError, match="disabled"):
            create_key(db, "k2", ["read"], "gym")


def test_operator_is_a_scope_of_its_own(factory):
    with transaction(factory) as db:
        admin, _ = create_key(db, "a", ["admin"])
        op, _ = create_key(db, "o", ["operator"])
    assert has_scope(admin, "read") and not has_scope(admin, "operator")
    assert has_scope(op, "operator") and not has_scope(op, "read")


@pytest.mark.parametrize("bad", ["", "Shop", "-a", "a b", "a/b", "x" * 41, "ä"])
def test_tenant_ids_are_slugs(factory, bad):
    with transaction(factory) as db, pytest.raises(TenantError, match="tenant id"):
        create_tenant(db, bad)


def test_settings_are_checked(factory):
    with transaction(factory) as db:
        tenant = create_tenant(db, "shop")
        with pytest.raises(TenantError, match="exists already"):
            create_tenant(db, "shop")
        with pytest.raises(TenantError, match="from 1 to 36500"):
            update_tenant(tenant, recording_retention_days=0)
        with pytest.raises(TenantError, match="avatar_retention_days .* from 1 to 36500"):
            update_tenant(tenant, avatar_retention_days=36501)
        with pytest.raises(TenantError, match="unknown tenant setting"):
            update_tenant(tenant, colour="red")
        update_tenant(tenant, recording_retention_days=3, anonymise_faces=True)
        assert tenant.recording_retention_days == 3 and tenant.anonymise_faces


def test_objects_are_prefixed_by_tenant():
    assert session_prefix("a", "s1") == "tenants/a/sessions/s1"
    assert job_work_prefix("a", "j1") == "tenants/a/jobs/j1/work"


def test_a_tenants_max_stage_names_a_reconstruction_stage(factory):
    from services.jobs import PIPELINE
    from services.tenants import STAGES

    assert PIPELINE[:-1] == STAGES  # every stage but the export
    with transaction(factory) as db:
        tenant = create_tenant(db, "kiosk", max_stage="stage2")
        assert tenant.max_stage == "stage2"
        for bad in ("export", "stage4", "Stage1"):
            with pytest.raises(TenantError, match="max_stage must be one of stage1, stage2"):
                update_tenant(tenant, max_stage=bad)
        assert update_tenant(tenant, max_stage=None).max_stage is None


@pytest.mark.parametrize(("maximum", "asked", "default", "plan"), [
    (None, None, "stage2", ["stage1", "stage2", "export"]),
    (None, "stage3", "stage1", ["stage1", "stage2", "stage3", "export"]),
    ("stage1", None, "stage3", ["stage1", "export"]),  # the default, capped
    ("stage3", None, "stage1", ["stage1", "export"]),  # a default under the maximum
    ("stage2", "stage2", "stage1", ["stage1", "stage2", "export"]),
    ("stage2", "stage1", "stage3", ["stage1", "export"]),
])
def test_a_new_jobs_plan_goes_as_far_as_asked_within_the_tenants_maximum(
        maximum, asked, default, plan):
    from services.models import Tenant
    from services.sessions import plan_for

    assert plan_for(Tenant(id="t", max_stage=maximum), asked, default) == plan


def test_asking_beyond_the_tenants_maximum_is_refused():
    from services.models import Tenant
    from services.sessions import StageNotAllowed, plan_for

    with pytest.raises(StageNotAllowed) as refused:
        plan_for(Tenant(id="t", max_stage="stage1"), "stage3", "stage1")
    assert str(refused.value) == "this tenant's jobs may run up to stage1; asked for stage3"
