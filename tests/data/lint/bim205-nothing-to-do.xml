<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM205: 'Calibrate' is a leaf with no operation and no message to wait
     for, so a vehicle that takes it has nothing to do. 'Classify', waiting
     for the CAD/CAC module's message, is fine. -->
<plan name="Nothing to do" format="1">
  <goal name="Mission">
    <goal name="Calibrate"/>
    <goal name="Classify">
      <condition><message type="contact-classified" source="cac"/></condition>
    </goal>
    <goal name="Survey">
      <dependency ref="Calibrate"/>
      <operation><waypoint><request><coordinate x="0" y="100"/></request></waypoint></operation>
    </goal>
  </goal>
</plan>
