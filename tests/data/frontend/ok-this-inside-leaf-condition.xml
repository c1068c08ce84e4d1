<?xml version="1.0" encoding="UTF-8"?>
<!-- Clean: ref="this" may sit anywhere inside a leaf's condition, here in
     an or with a message from the CAD/CAC module. -->
<plan name="Survey" format="1">
  <goal name="Mission">
    <goal name="Hold for Classification">
      <condition>
        <or>
          <message type="classified" source="cad-cac"/>
          <completed ref="this"/>
        </or>
      </condition>
      <operation>
        <loiter duration="300" radius="5"><coordinate x="40" y="60" z="4"/></loiter>
      </operation>
    </goal>
  </goal>
</plan>
