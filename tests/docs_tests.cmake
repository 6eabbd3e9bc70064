# Tests of the documentation: links that resolve and configuration keys that are documented.
