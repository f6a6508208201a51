"""Schemathesis hooks of the contract test (``SCHEMATHESIS_HOOKS``).

- A client sends a new ``Idempotency-Key`` with each new request, so every generated request
  gets its own (a key reused with another body is answered 422 by design).
- The run keeps its own credentials: a generated request that would revoke the test's key
  (``DELTA_CONTRACT_KEY_ID``) or disable or purge its tenant (``default``) is sent for an id
  that does not exist instead; everything after it would otherwise answer 401.
"""

import os
import uuid

import schemathesis

#: tus PATCH bodies are plain bytes.
schemathesis.serializer.alias("application/offset+octet-stream", "application/octet-stream")

OWN_TENANT = "default"
#: (method, path template, path parameter) -> the value that must not be sent.
PROTECTED = {("DELETE", "/v1/keys/{key_id}", "key_id"): os.environ.get("DELTA_CONTRACT_KEY_ID"),
             ("DELETE", "/v1/tenants/{tenant_id}", "tenant_id"): OWN_TENANT,
             ("POST", "/v1/tenants/{tenant_id}/disable", "tenant_id"): OWN_TENANT}


@schemathesis.hook
def before_call(context, case, kwargs) -> None:
    headers = case.headers or {}
    if "Idempotency-Key" in headers:
        headers["Idempotency-Key"] = uuid.uuid4().hex
    for (method, path, name), value in PROTECTED.items():
        params = case.path_parameters or {}
        if case.method.upper() == method and case.path == path and params.get(name) == value:
            params[name] = "not-" + uuid.uuid4().hex[:8]
