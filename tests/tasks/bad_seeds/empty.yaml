# An empty seed file.
