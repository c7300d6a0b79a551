namespace inundate::geometry {}
