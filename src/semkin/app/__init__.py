"""The application layer: orchestrator, run sessions, artifacts, the run report, records and the browser view."""
