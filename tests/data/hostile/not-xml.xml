{"plan": {"name": "Survey", "format": 1}}
