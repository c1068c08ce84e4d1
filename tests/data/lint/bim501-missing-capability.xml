<?xml version="1.0" encoding="UTF-8"?>
<!-- BIM501: no vehicle carries a sampler; and although REMUS has the sidescan and
     Nessie III camera and hover, no single vehicle can inspect while the
     parent goal runs its sidescan. -->
<plan name="Missing capability" format="1">
  <fleet>
    <vehicle name="REMUS" id="1" speed="2.0" capabilities="sidescan"/>
    <vehicle name="Nessie III" id="2" speed="0.8" capabilities="camera hover"/>
  </fleet>
  <goal name="Mission">
    <goal name="Sample Seabed">
      <operation><action type="take-sample" capability="sampler"/></operation>
    </goal>
    <goal name="Search">
      <operation><sidescan/></operation>
      <goal name="Look Closer">
        <operation><inspect><coordinate x="40" y="60"/></inspect></operation>
      </goal>
    </goal>
  </goal>
</plan>
