# filled in by the model stage
