"""Celery stage workers: ``services.worker.celery_app.app`` runs the fitting core on queued jobs."""
