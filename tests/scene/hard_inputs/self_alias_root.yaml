&root [*root, {a: *root}]
