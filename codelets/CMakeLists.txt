# codelet library: added with the runtime
