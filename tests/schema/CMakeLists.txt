# Tests for schema/.
