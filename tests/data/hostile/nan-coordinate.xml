<?xml version="1.0" encoding="UTF-8"?>
<!-- NaN and INF are valid xs:double lexicals; a position must be finite. -->
<plan name="Not a number" format="1">
  <fleet>
    <vehicle name="A" id="1" speed="2" x="NaN" y="0"/>
  </fleet>
  <goal name="Mission">
    <goal name="Go">
      <operation>
        <waypoint><request><coordinate x="10" y="INF"/></request></waypoint>
      </operation>
    </goal>
    <goal name="Hold">
      <operation><loiter duration="1e400"/></operation>
    </goal>
  </goal>
</plan>
