<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM502: a speed no vehicle of the fleet reaches, a zero tolerance that
     can never be met, a lawnmower whose legs lie on top of each other, and a
     loiter that never ends. -->
<plan name="Bad parameters" format="1">
  <fleet>
    <vehicle name="REMUS" id="1" speed="2.0"/>
  </fleet>
  <goal name="Mission">
    <goal name="Dash">
      <operation>
        <waypoint>
          <request><coordinate x="0" y="500"/><speed value="3.5"/></request>
          <tolerance><coordinate x="2" y="2" z="0"/></tolerance>
        </waypoint>
      </operation>
    </goal>
    <goal name="Mow">
      <operation>
        <lawnmower legs="4" leg-length="200"><origin x="0" y="0"/></lawnmower>
      </operation>
    </goal>
    <goal name="Hold">
      <operation><loiter duration="INF"/></operation>
    </goal>
  </goal>
</plan>
