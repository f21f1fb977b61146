# An empty runner configuration.
