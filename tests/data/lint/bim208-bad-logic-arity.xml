<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM208: an atleast that asks for 3 of 2 alternatives can never hold, and
     an empty and is always true (most likely an unfinished edit). -->
<plan name="Bad arity" format="1">
  <goal name="Mission">
    <condition>
      <atleast n="3">
        <completed ref="Route A"/>
        <completed ref="Route B"/>
      </atleast>
    </condition>
    <goal name="Route A">
      <dependency><and/></dependency>
      <operation><waypoint><request><coordinate x="0" y="500"/></request></waypoint></operation>
    </goal>
    <goal name="Route B">
      <operation><waypoint><request><coordinate x="0" y="-500"/></request></waypoint></operation>
    </goal>
  </goal>
</plan>
