# Owned by the executor work (issue 6).
