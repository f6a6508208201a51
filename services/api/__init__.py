"""The HTTP gateway: ``create_app()`` builds the FastAPI application."""
