<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE plan [
  <!ENTITY host SYSTEM "file:///etc/hostname">
]>
<plan name="&host;" format="1">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
