# Tests for lint/.
