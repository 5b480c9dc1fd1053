# Test data: a file with no YAML document (only this comment).
