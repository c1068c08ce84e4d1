# Tests for executor/.
