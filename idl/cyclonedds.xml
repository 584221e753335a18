<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Cyclone DDS 0.10 configuration for swima-swarm on one machine (loopback).
  Used when CYCLONEDDS_URI is unset (swima::dds::UseProjectConfigUnlessSet); set CYCLONEDDS_URI
  to your own file to override it. Each setting is explained in idl/TOPICS.md ("Transport").
-->
<CycloneDDS xmlns="https://cdds.io/config"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:schemaLocation="https://cdds.io/config https://raw.githubusercontent.com/eclipse-cyclonedds/cyclonedds/releases/0.10.x/etc/cyclonedds.xsd">
  <Domain Id="any">
    <General>
      <!-- Loopback only; lo has no multicast here, so discovery is unicast to the peers below. -->
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <!-- Loopback MTU is 64 kB: large datagrams cut a 1 MB frame into ~17 fragments, not ~780. -->
      <MaxMessageSize>65000B</MaxMessageSize>
      <FragmentSize>62000B</FragmentSize>
      <MaxRexmitMessageSize>65000B</MaxRexmitMessageSize>
    </General>
    <Discovery>
      <!-- One index per process (all participants of a process share one Cyclone instance).
           Indices 0..119 keep the unicast ports of a domain inside its 250-port block. -->
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>119</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <!-- Answer a newcomer's SPDP within 1 s (the maximum allowed; the default made late
           joiners wait 14-17 s to see 1000 participants here). -->
      <SPDPResponseMaxDelay>1s</SPDPResponseMaxDelay>
      <!-- Bursts of discovery and frame fragments; the kernel caps this at net.core.rmem_max. -->
      <SocketReceiveBufferSize min="default" max="4MB"/>
    </Internal>
  </Domain>
</CycloneDDS>
