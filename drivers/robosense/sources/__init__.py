"""Where RoboSense packets come from: UDP sockets, pcap replay, capture files."""
