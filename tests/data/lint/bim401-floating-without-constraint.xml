<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM401: a floating goal runs while its constraint holds; without one it
     would preempt everything, always. -->
<plan name="Floating without constraint" format="1">
  <goal name="Mission">
    <goal name="Survey">
      <operation><waypoint><request><coordinate x="0" y="200"/></request></waypoint></operation>
    </goal>
    <goal name="Surface Check" floating="true" priority="10">
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
