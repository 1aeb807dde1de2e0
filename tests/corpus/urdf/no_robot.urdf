<?xml version="1.0"?>
<!-- XML without a robot element. -->
<model name="x"/>
