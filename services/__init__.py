"""Delta's services: the FastAPI gateway (``services.api``) and the Celery stage workers
(``services.worker``) over shared service modules (``sessions``, ``jobs``, ``queue``,
``storage``, ...); the gateway never imports the worker. They route, validate, authorise,
queue and store; the fitting itself is ``delta_core``."""
