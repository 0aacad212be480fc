# filled in by the filter stage
