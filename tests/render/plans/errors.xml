<?xml version="1.0" encoding="UTF-8"?>
<!-- A plan the front end rejects: a dependency on a goal that does not exist. -->
<plan name="Broken reference" format="1">
  <goal name="Mission">
    <goal name="Survey">
      <operation><sidescan/></operation>
      <goal name="Leg">
        <dependency ref="Launch"/>
        <operation>
          <lawnmower legs="2" leg-length="100" spacing="20"><origin x="0" y="0" z="2"/></lawnmower>
        </operation>
      </goal>
    </goal>
    <goal name="Home"><operation><surface/></operation></goal>
  </goal>
</plan>
