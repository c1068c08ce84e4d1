# Tests for cli/.
