namespace inundate::tools {}
