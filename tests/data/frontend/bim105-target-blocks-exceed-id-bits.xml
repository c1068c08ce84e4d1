<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM105: 3 static goals (S = 3) plus 2 vehicles x 16 targets x 2
     template goals = 67 ids, but id-bits="6" gives 64. -->
<plan name="Survey" format="1" id-bits="6">
  <fleet>
    <vehicle name="REMUS" id="1" speed="2.0" capabilities="sidescan"/>
    <vehicle name="Nessie III" id="2" speed="0.8" capabilities="camera hover"/>
  </fleet>
  <targets max-per-vehicle="16">
    <goal name="Target">
      <goal name="Inspect Target"><operation><inspect/></operation></goal>
    </goal>
  </targets>
  <goal name="Mission">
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
</plan>
