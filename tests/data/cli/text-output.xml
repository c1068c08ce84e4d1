<?xml version="1.0" encoding="UTF-8"?>
<!-- Golden case of the text printer: a note and help, a tab before the
     column of a finding, and multibyte names before a column. -->
<plan name="Text output" format="1">
  <definitions>
	<number name="slow" value="0.5"/>
  </definitions>
  <goal name="Mission">
    <goal name="Légende">
      <operation><surface/></operation>
    </goal>
    <goal name="Légende">
      <operation><surface/></operation>
    </goal>
    <goal name="Ünïcødé 水"><dependency ref="Nope"/><operation><surface/></operation></goal>
  </goal>
</plan>
