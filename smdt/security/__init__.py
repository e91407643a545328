"""Who may talk to the twin: the field's CA and certificates (pki), TLS settings of zenoh and
HTTP (tls), and the cloud router's access control generated from the deployment (acl)."""
