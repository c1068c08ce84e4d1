<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM101: the target template shares the plan's name space: a static
     goal cannot be called "Target" too. The template comes first in the
     document, so the static goal is the duplicate. -->
<plan name="Survey" format="1">
  <fleet>
    <vehicle name="Nessie III" id="2" speed="0.8" capabilities="camera hover"/>
  </fleet>
  <targets>
    <goal name="Target"><operation><inspect/></operation></goal>
  </targets>
  <goal name="Mission">
    <goal name="Target"><operation><surface/></operation></goal>
  </goal>
</plan>
