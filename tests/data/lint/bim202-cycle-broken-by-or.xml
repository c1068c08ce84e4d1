<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM202, not BIM201: 'Cross Field' and 'Clear Field' wait on each other,
     but 'Cross Field' may also start once 'Survey Corridor' is done, which
     breaks the cycle. A naive cycle check would call this a deadlock. -->
<plan name="Cycle broken by an or" format="1">
  <goal name="Mission">
    <goal name="Survey Corridor">
      <operation><waypoint><request><coordinate x="0" y="100"/></request></waypoint></operation>
    </goal>
    <goal name="Cross Field">
      <dependency>
        <or>
          <completed ref="Clear Field"/>
          <completed ref="Survey Corridor"/>
        </or>
      </dependency>
      <operation><waypoint><request><coordinate x="0" y="400"/></request></waypoint></operation>
    </goal>
    <goal name="Clear Field">
      <dependency ref="Cross Field"/>
      <operation>
        <lawnmower legs="2" leg-length="100" spacing="20"><origin x="0" y="200"/></lawnmower>
      </operation>
    </goal>
  </goal>
</plan>
