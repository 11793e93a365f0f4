# Host simulator (being written): scene loading, reference renderer, reports.
