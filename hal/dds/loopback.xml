<?xml version="1.0" encoding="UTF-8" ?>
<!-- Cyclone DDS 0.10 configuration for tests and local use: everything stays
     on the loopback interface (multicast discovery on lo), so runs on this
     machine never reach the network. Use it with
       CYCLONEDDS_URI=file://$PWD/hal/dds/loopback.xml
     and a domain id of your own (the tools' domain flag or VIGIL_DDS_DOMAIN). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
  </Domain>
</CycloneDDS>
