"""Delta's services: the FastAPI gateway (``services.api``) and the Celery stage workers
(``services.worker``). They route, validate, authorise, queue and store; the fitting itself is
``delta_core``."""
