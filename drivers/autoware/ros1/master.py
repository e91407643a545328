"""The ROS 1 master and slave XML-RPC calls SMDT makes itself (ROS wiki "ROS/Master_API",
"ROS/Parameter Server API", "ROS/Slave_API"): parameters, node look-up, asking a node to shut
down, the publishers of a topic. Plain stdlib XML-RPC: no rospy needed for these."""

from __future__ import annotations

import xmlrpc.client
from typing import Any

from smdt.drivers.autoware.ros1.client import Ros1Error

_OK = 1


class Ros1Master:
    """Calls on the master at `uri` as `caller_id`; every failure is a Ros1Error."""

    def __init__(self, uri: str, caller_id: str, timeout_s: float = 5.0) -> None:
        self.uri, self.caller_id, self.timeout_s = uri, caller_id, timeout_s

    def _call(self, uri: str, method: str, *args: Any) -> Any:
        transport = _TimeoutTransport(self.timeout_s)
        try:
            proxy = xmlrpc.client.ServerProxy(uri, transport=transport)
            code, status, value = getattr(proxy, method)(self.caller_id, *args)
        except (OSError, xmlrpc.client.Error, ValueError) as err:
            raise Ros1Error(f"{method} on {uri}: {err}") from err
        if code != _OK:
            raise Ros1Error(f"{method} on {uri}: {status}")
        return value

    def set_param(self, name: str, value: Any) -> None:
        self._call(self.uri, "setParam", name, value)

    def get_param(self, name: str) -> Any:
        return self._call(self.uri, "getParam", name)

    def lookup_node(self, name: str) -> str | None:
        """The node's XML-RPC URI, None when the master does not know it."""
        try:
            return str(self._call(self.uri, "lookupNode", name))
        except Ros1Error as err:
            if "unknown node" in str(err).lower() or "no node" in str(err).lower():
                return None
            raise

    def shutdown_node(self, node_uri: str, reason: str) -> None:
        """The slave API's shutdown: what `rosnode kill` does. A node that drops the connection
        (it exits while answering) or is already gone has done what was asked."""
        try:
            self._call(node_uri, "shutdown", reason)
        except Ros1Error as err:
            if not isinstance(err.__cause__, (ConnectionError, xmlrpc.client.ProtocolError)):
                raise

    def publishers(self, topic: str) -> list[str]:
        pubs, _subs, _srvs = self._call(self.uri, "getSystemState")
        return list(dict(pubs).get(topic, []))


class _TimeoutTransport(xmlrpc.client.Transport):
    def __init__(self, timeout_s: float) -> None:
        super().__init__()
        self.timeout_s = timeout_s

    def make_connection(self, host: Any) -> Any:
        conn = super().make_connection(host)
        conn.timeout = self.timeout_s
        return conn
