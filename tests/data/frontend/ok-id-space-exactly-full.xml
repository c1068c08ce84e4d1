<?xml version="1.0" encoding="UTF-8"?>
<!-- Clean: S = 4 static ids plus 2 vehicles x 6 targets x 1 goal = 16
     ids, exactly 2^4: the last target id is 15. -->
<plan name="Survey" format="1" id-bits="4">
  <fleet>
    <vehicle name="REMUS" id="1" speed="2.0" capabilities="sidescan"/>
    <vehicle name="Nessie III" id="2" speed="0.8" capabilities="camera hover"/>
  </fleet>
  <targets max-per-vehicle="6">
    <goal name="Target"><operation><inspect/></operation></goal>
  </targets>
  <goal name="Mission">
    <goal name="Search">
      <operation><sidescan/></operation>
      <goal name="Leg 1">
        <operation>
          <lawnmower legs="1" leg-length="200"><origin x="0" y="0" z="3"/></lawnmower>
        </operation>
      </goal>
      <goal name="Leg 2">
        <operation>
          <lawnmower legs="1" leg-length="200" heading="180"><origin x="25" y="200" z="3"/></lawnmower>
        </operation>
      </goal>
    </goal>
  </goal>
</plan>
