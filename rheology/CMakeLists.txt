# rheology: filled in by its issue.
