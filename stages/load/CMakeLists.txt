# filled in by the load stage
