<?xml version="1.0" encoding="UTF-8"?>
<!-- Every element of the diagram's visual language, for the golden tests. -->
<plan name="Feature tour" format="1" id-bits="12">
  <definitions>
    <coordinate name="dock" x="-5" y="0" z="0"/>
    <number name="cruise" value="1.5"/>
  </definitions>
  <world>
    <variable name="leak" type="bool" source="leak-detector"/>
    <variable name="battery" type="number" min="0" max="100" source="power"/>
  </world>
  <fleet>
    <vehicle name="Alpha" id="1" speed="2" capabilities="sidescan camera hover"/>
  </fleet>
  <targets max-per-vehicle="4" priority="9">
    <goal name="Target">
      <goal name="Approach">
        <operation><waypoint><request><coordinate ref="target"/></request></waypoint></operation>
      </goal>
      <goal name="Film">
        <dependency ref="Approach"/>
        <operation><inspect duration="20"/></operation>
      </goal>
    </goal>
  </targets>
  <goal name="Mission">
    <goal name="Survey" execution-lock="true" completion-lock="true">
      <condition>
        <atleast n="2">
          <completed ref="Leg A"/>
          <completed ref="Leg B"/>
          <completed ref="Leg C"/>
        </atleast>
      </condition>
      <operation><sidescan range="30"/></operation>
      <goal name="Leg A" priority="7">
        <operation>
          <lawnmower legs="4" leg-length="200" spacing="25" heading="90">
            <origin x="0" y="0" z="2"/>
          </lawnmower>
        </operation>
      </goal>
      <goal name="Leg B">
        <operation><loiter duration="60"><coordinate x="10" y="20" z="3"/></loiter></operation>
      </goal>
      <goal name="Leg C">
        <condition><message type="contact" source="cad"/></condition>
        <operation><camera/></operation>
      </goal>
    </goal>
    <goal name="Return">
      <dependency>
        <or>
          <completed ref="Survey"/>
          <completed ref="Leg B"/>
        </or>
      </dependency>
      <constraint><var name="battery" op="ge" value="20"/></constraint>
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
    <goal name="Winch" priority="2">
      <dependency ref="Return"/>
      <operation>
        <action type="winch" capability="hover" duration="5">
          <param name="length" value="3"/>
        </action>
      </operation>
    </goal>
  </goal>
</plan>
