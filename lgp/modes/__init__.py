"""What the trajectory program and the certificate agree on, read by both and owned by
neither: the refinement declaration (mode switches, what each fluent means), the modes along a
skeleton, the trajectory they exchange, and the tolerances."""
