<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE plan [
  <!ENTITY xxe SYSTEM "file:///etc/passwd">
]>
<plan name="Survey" format="1">
  <goal name="Mission">&xxe;<operation><surface/></operation></goal>
</plan>
