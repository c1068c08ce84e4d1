<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE plan [
  <!ENTITY % remote SYSTEM "http://127.0.0.1:9/evil.dtd">
  %remote;
]>
<plan name="Survey" format="1">
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
