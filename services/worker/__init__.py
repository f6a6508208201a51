"""Celery stage workers: the tasks (``services.worker.tasks``) that run the fitting core on
queued jobs, and the worker's settings."""
