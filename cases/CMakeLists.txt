# cases: filled in by its issue.
