<?xml version="1.0" encoding="UTF-8"?>
<!-- The small plan of the binary format's golden test
     (tests/data/binary/small.bpl.hex) and of the walk-through in
     docs/binary-format.md. -->
<plan name="Small" format="1" id-bits="8">
  <definitions>
    <number name="cruise" value="1.5"/>
    <coordinate name="dock" x="0" y="-10" z="0"/>
  </definitions>
  <world>
    <variable name="leak" type="bool" source="leak-detector"/>
  </world>
  <fleet>
    <vehicle name="A" id="1" speed="2" capabilities="sidescan"/>
    <vehicle name="B" id="2" speed="0.8" capabilities="camera hover"/>
  </fleet>
  <targets max-per-vehicle="4">
    <goal name="Target"><operation><inspect/></operation></goal>
  </targets>
  <goal name="Mission">
    <goal name="Survey">
      <operation>
        <lawnmower legs="2" leg-length="100" spacing="20">
          <origin x="0" y="0" z="2"/>
        </lawnmower>
      </operation>
    </goal>
    <goal name="Return">
      <dependency ref="Survey"/>
      <operation>
        <waypoint>
          <request><coordinate ref="dock"/><speed ref="cruise"/></request>
        </waypoint>
      </operation>
    </goal>
    <goal name="Leak" floating="true" priority="10">
      <constraint><var name="leak" op="eq" value="true"/></constraint>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
