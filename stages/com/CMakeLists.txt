# filled in by the com stage
