<?xml version="1.0" encoding="UTF-8"?>
<!-- Golden case of an unreadable file next to a clean one: exit 2, the
     message on stderr. -->
<plan name="Clean" format="1">
  <goal name="Mission">
    <operation><surface/></operation>
  </goal>
</plan>
