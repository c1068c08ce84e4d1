# Tests for render/.
