# CLI end-to-end tests (label cli)
