# integrators: filled in by its issue.
