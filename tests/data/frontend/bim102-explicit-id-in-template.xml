<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM102: template goals get their ids from the target's id block. -->
<plan name="Survey" format="1">
  <fleet>
    <vehicle name="Nessie III" id="2" speed="0.8" capabilities="camera hover"/>
  </fleet>
  <targets>
    <goal name="Target" id="100"><operation><inspect/></operation></goal>
  </targets>
  <goal name="Mission"><operation><surface/></operation></goal>
</plan>
