# filled in by the events stage
