<?xml version="1.0" encoding="UTF-8"?>
<!-- lint with fixes: the reference "Lge" becomes "Leg" (the only close name),
     the unused definition goes with its line, "Leg C" stays (two names
     are as close); comments, spacing and the CRLF line below are kept. -->
<plan name="Fix" format="1">
  <definitions>
    <number name="unused" value="1"/>
    <number name="speed"   value="2"/> <!-- also unused, shares its line -->
  </definitions>
  <goal name="Mission">
    <condition><and><completed  ref = "Lge" /><completed ref="Leg C"/></and></condition>
    <goal name="Leg"><operation><surface/></operation></goal>
    <goal name="Leg A"><operation><surface/></operation></goal>
    <goal name="Leg B"><operation><surface/></operation></goal>
  </goal>
</plan>
