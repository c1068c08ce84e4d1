<?xml version="1.0" encoding="UTF-8"?>
<!-- Integers beyond 64 bits in every integer attribute kind. -->
<plan name="Huge" format="1" id-bits="18446744073709551617">
  <fleet>
    <vehicle name="A" id="340282366920938463463374607431768211456" speed="2"/>
  </fleet>
  <targets max-per-vehicle="99999999999999999999999"
           priority="-99999999999999999999999">
    <goal name="Target"><operation><inspect/></operation></goal>
  </targets>
  <goal name="Mission" id="18446744073709551616" priority="18446744073709551616">
    <goal name="Mow">
      <operation>
        <lawnmower legs="99999999999999999999999" leg-length="10">
          <origin x="0" y="0"/>
        </lawnmower>
      </operation>
    </goal>
  </goal>
</plan>
