<?xml version="1.0" encoding="UTF-8"?>
<!-- Clean: closeTol is only used inside the target template, which
     counts as a use. -->
<plan name="Survey" format="1">
  <definitions>
    <coordinate name="closeTol" x="1" y="1" z="0.5"/>
  </definitions>
  <fleet>
    <vehicle name="Nessie III" id="2" speed="0.8" capabilities="camera hover"/>
  </fleet>
  <targets>
    <goal name="Target">
      <operation>
        <waypoint>
          <request><coordinate ref="target"/></request>
          <tolerance><coordinate ref="closeTol"/></tolerance>
        </waypoint>
      </operation>
    </goal>
  </targets>
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
