<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM504: the template's goals exist only as per-target copies, so a
     static goal cannot depend on 'Target'; and an inspect outside the
     template has no target to look at. -->
<plan name="Target template problems" format="1">
  <targets>
    <goal name="Target"><operation><inspect/></operation></goal>
  </targets>
  <goal name="Mission">
    <goal name="Search">
      <operation>
        <lawnmower legs="4" leg-length="200" spacing="25"><origin x="0" y="0"/></lawnmower>
      </operation>
    </goal>
    <goal name="Report">
      <dependency ref="Target"/>
      <operation><surface/></operation>
    </goal>
    <goal name="Second Look">
      <operation><inspect/></operation>
    </goal>
  </goal>
</plan>
