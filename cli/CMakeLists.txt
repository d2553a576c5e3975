# CLI: added with the runtime
